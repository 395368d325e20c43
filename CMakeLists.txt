# imuq -- CMake build. The source lists come from sources.mk, the same file the Makefile uses.
cmake_minimum_required(VERSION 3.16)

# ---- source lists: the "NAME := files" lines of sources.mk ---------------------------------
include("${CMAKE_CURRENT_LIST_DIR}/cmake/imuq_sources.cmake")

# ---- ESP-IDF: imuq as a component (ESP_PLATFORM is set by IDF's build system) -------------
# IDF includes this file twice: in a script-mode early expansion, where idf_component_register
# only records requirements and returns, and then in the build. project() and the rest of
# this file are not for IDF.
if(ESP_PLATFORM)
  # internal headers are included by relative path: no private include directory
  idf_component_register(SRCS ${IMUQ_LIB_SRCS} INCLUDE_DIRS include)
  if(NOT CMAKE_BUILD_EARLY_EXPANSION)
    # sqrtf as one instruction on FPU targets; the library never reads errno
    target_compile_options(${COMPONENT_LIB} PRIVATE -fno-math-errno)
  endif()
  return()
endif()

project(imuq VERSION 0.1.0 LANGUAGES C
        DESCRIPTION "Quaternion math, orientation filters and CAN output for IMU firmware")

option(IMUQ_BUILD_TESTS "Build the unit-test suites and register them with CTest" ${PROJECT_IS_TOP_LEVEL})
option(IMUQ_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" ON)

if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
  set(IMUQ_WARN_FLAGS -Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion -Wdouble-promotion
      -Wfloat-equal -Wshadow -Wundef -Wcast-align -Wmissing-prototypes)
  if(IMUQ_WARNINGS_AS_ERRORS)
    list(APPEND IMUQ_WARN_FLAGS -Werror)
  endif()
else()
  set(IMUQ_WARN_FLAGS "")
endif()

# ---- the library -----------------------------------------------------------------------------
add_library(imuq STATIC ${IMUQ_LIB_SRCS})
add_library(imuq::imuq ALIAS imuq)
target_include_directories(imuq
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  )
target_compile_features(imuq PUBLIC c_std_99)
set_target_properties(imuq PROPERTIES C_EXTENSIONS OFF)
target_compile_options(imuq PRIVATE ${IMUQ_WARN_FLAGS})
if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(imuq PRIVATE -fno-math-errno)
endif()
# libm is needed for sqrtf & co. on hosted Unix-like systems.
if(NOT CMAKE_SYSTEM_NAME STREQUAL "Generic")
  include(CheckLibraryExists)
  check_library_exists(m sqrtf "" IMUQ_HAVE_LIBM)
  if(IMUQ_HAVE_LIBM)
    target_link_libraries(imuq PUBLIC m)
  endif()
endif()

# ---- tests -------------------------------------------------------------------------------------
if(IMUQ_BUILD_TESTS AND NOT CMAKE_SYSTEM_NAME STREQUAL "Generic")
  enable_testing()
  set(IMUQ_HOST_SRCS ${IMUQ_HOST_SRCS_COMMON} ${IMUQ_HOST_SRCS_REPLAY} ${IMUQ_HOST_SRCS_ROBUST}
      ${IMUQ_HOST_SRCS_CAN} ${IMUQ_HOST_SRCS_SIM})
  add_library(imuq_host STATIC ${IMUQ_HOST_SRCS})
  target_include_directories(imuq_host PUBLIC ${PROJECT_SOURCE_DIR}/host_sim)
  # The viewer page template, compiled in as an array of lines (host_sim/sim/viewer.h).
  set(IMUQ_VIEWER_GEN ${PROJECT_BINARY_DIR}/gen/viewer_html.c)
  add_custom_command(OUTPUT ${IMUQ_VIEWER_GEN}
    COMMAND sh ${PROJECT_SOURCE_DIR}/host_sim/tools/embed_text.sh imuq_viewer_html
            ${PROJECT_SOURCE_DIR}/host_sim/sim/viewer.html ${IMUQ_VIEWER_GEN}
    DEPENDS ${PROJECT_SOURCE_DIR}/host_sim/sim/viewer.html
            ${PROJECT_SOURCE_DIR}/host_sim/tools/embed_text.sh)
  target_sources(imuq_host PRIVATE ${IMUQ_VIEWER_GEN})
  target_link_libraries(imuq_host PUBLIC imuq::imuq)
  target_compile_options(imuq_host PRIVATE ${IMUQ_WARN_FLAGS})
  set_target_properties(imuq_host PROPERTIES C_EXTENSIONS OFF)

  add_library(imuq_test_harness STATIC test/harness/imuq_test.c)
  target_include_directories(imuq_test_harness PUBLIC ${PROJECT_SOURCE_DIR}/test/harness)
  target_compile_options(imuq_test_harness PRIVATE ${IMUQ_WARN_FLAGS})

  add_library(imuq_test_util STATIC ${IMUQ_TEST_UTIL_SRCS})
  target_include_directories(imuq_test_util PUBLIC ${PROJECT_SOURCE_DIR}/test)
  target_link_libraries(imuq_test_util PUBLIC imuq::imuq)
  target_compile_options(imuq_test_util PRIVATE ${IMUQ_WARN_FLAGS})
  set_target_properties(imuq_test_util PROPERTIES C_EXTENSIONS OFF)

  set(IMUQ_TESTS ${IMUQ_TESTS_CORE} ${IMUQ_TESTS_DUALQUAT} ${IMUQ_TESTS_FIXED} ${IMUQ_TESTS_FILTER}
      ${IMUQ_TESTS_CAN} ${IMUQ_TESTS_BUS} ${IMUQ_TESTS_ROBUST} ${IMUQ_TESTS_SENSOR} ${IMUQ_TESTS_HOST})
  foreach(_suite IN LISTS IMUQ_TESTS)
    add_executable(${_suite} test/${_suite}.c)
    target_include_directories(${_suite} PRIVATE ${PROJECT_SOURCE_DIR}/test)
    target_link_libraries(${_suite} PRIVATE imuq_test_harness imuq_test_util imuq_host imuq::imuq)
    target_compile_options(${_suite} PRIVATE ${IMUQ_WARN_FLAGS})
    set_target_properties(${_suite} PROPERTIES C_EXTENSIONS OFF)
    add_test(NAME ${_suite} COMMAND ${_suite} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(${_suite} PROPERTIES FAIL_REGULAR_EXPRESSION ": FAIL ")
  endforeach()
  # Every cell of the bad-input matrix (docs/reliability.md) names a test of a test_bad_* suite.
  # The include graph of src/ and include/imuq/: no cycle, no upward or sideways include.
  add_test(NAME check_includes
           COMMAND sh ${PROJECT_SOURCE_DIR}/test/scripts/check_includes.sh ${PROJECT_SOURCE_DIR})
  add_test(NAME check_bad_matrix
           COMMAND sh ${PROJECT_SOURCE_DIR}/test/scripts/check_bad_matrix.sh ${PROJECT_SOURCE_DIR})
  # The ```c blocks of README.md compile and link against the library.
  add_test(NAME check_readme_examples
           COMMAND sh ${PROJECT_SOURCE_DIR}/test/scripts/check_readme_examples.sh
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/readme $<TARGET_FILE:imuq>
                   ${CMAKE_C_COMPILER} -std=c99 -Wall -Wextra -Werror)
endif()

# ---- install: headers, library, CMake package, pkg-config -----------------------------------
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS imuq EXPORT imuqTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${IMUQ_HDRS} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/imuq)
install(EXPORT imuqTargets NAMESPACE imuq:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/imuq)
configure_package_config_file(cmake/imuqConfig.cmake.in
  ${PROJECT_BINARY_DIR}/imuqConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/imuq)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/imuqConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/imuqConfig.cmake ${PROJECT_BINARY_DIR}/imuqConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/imuq)
if(IMUQ_HAVE_LIBM)
  set(IMUQ_PC_LIBS_PRIVATE "-lm")
endif()
# imuq.pc finds its prefix relative to itself, so an install with --prefix stays usable.
file(RELATIVE_PATH IMUQ_PC_UP "/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/")
string(REGEX REPLACE "/$" "" IMUQ_PC_UP "${IMUQ_PC_UP}")
configure_file(cmake/imuq.pc.in ${PROJECT_BINARY_DIR}/imuq.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/imuq.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
