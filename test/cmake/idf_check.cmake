# ESP-IDF check of CMakeLists.txt's idf_component_register branch, without ESP-IDF: the two
# ways IDF (v4.4 / v5, build system v1) enters a component's CMakeLists.txt, emulated.
#   cmake -DIMUQ_DIR=<top> -DWORK=<dir> -P test/cmake/idf_check.cmake
# 1. Early expansion: IDF includes the file in script mode with CMAKE_BUILD_EARLY_EXPANSION
#    set and an idf_component_register macro that records the arguments and return()s.
#    Passes when the file runs in script mode, registers exactly once, and the SRCS are the
#    library sources of sources.mk (parsed here independently).
# 2. Build: IDF add_subdirectory()s the component after project(), with COMPONENT_LIB set
#    and an idf_component_register that creates that library. The emulation builds it with
#    the host compiler and links a program through the component's INCLUDE_DIRS only; passes
#    when it builds and runs, the options carry -fno-math-errno, and the plain build's targets
#    (imuq, the tests, install rules) stay out.
cmake_minimum_required(VERSION 3.16)
if(NOT IMUQ_DIR OR NOT WORK)
  message(FATAL_ERROR "usage: cmake -DIMUQ_DIR=<top> -DWORK=<dir> -P idf_check.cmake")
endif()

# the expected list, read from sources.mk without the project's own parser
file(STRINGS "${IMUQ_DIR}/sources.mk" _lines REGEX "^IMUQ_SRCS_[A-Z0-9_]+ *:=")
set(want "")
foreach(_l IN LISTS _lines)
  string(REGEX REPLACE "^IMUQ_SRCS_[A-Z0-9_]+ *:= *" "" _v "${_l}")
  string(REGEX REPLACE " +" ";" _v "${_v}")
  list(APPEND want ${_v})
endforeach()
list(SORT want)
list(LENGTH want nwant)

# ---- 1. early expansion (this script runs in script mode, as IDF's does) ------------------
set(ESP_PLATFORM 1)
set(CMAKE_BUILD_EARLY_EXPANSION 1)
set(__registered 0)
macro(idf_component_register)
  cmake_parse_arguments(_ "WHOLE_ARCHIVE" "KCONFIG;KCONFIG_PROJBUILD"
    "SRCS;SRC_DIRS;EXCLUDE_SRCS;INCLUDE_DIRS;PRIV_INCLUDE_DIRS;LDFRAGMENTS;REQUIRES;PRIV_REQUIRES;REQUIRED_IDF_TARGETS;EMBED_FILES;EMBED_TXTFILES"
    ${ARGN})
  math(EXPR __registered "${__registered} + 1")
  set(__early_srcs ${__SRCS})
  set(__early_unparsed ${__UNPARSED_ARGUMENTS})
  return()
endmacro()
include("${IMUQ_DIR}/CMakeLists.txt")
if(NOT __registered EQUAL 1)
  message(FATAL_ERROR "idf early expansion: idf_component_register called ${__registered} times")
endif()
if(__early_unparsed)
  message(FATAL_ERROR "idf early expansion: unknown arguments ${__early_unparsed}")
endif()
set(got ${__early_srcs})
list(SORT got)
if(NOT got STREQUAL want)
  message(FATAL_ERROR "idf early expansion: SRCS\n  ${got}\ndiffer from sources.mk\n  ${want}")
endif()
message(STATUS "idf early expansion: registered once, SRCS = the ${nwant} sources of sources.mk")

# ---- 2. the build -------------------------------------------------------------------------
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}/app")
file(WRITE "${WORK}/app/CMakeLists.txt" [=[
cmake_minimum_required(VERSION 3.16)
project(idf_emulation C)
set(ESP_PLATFORM 1 CACHE BOOL "" FORCE)
# idf_component_register as the IDF build phase does it, reduced to what a component sees:
# a static library COMPONENT_LIB from SRCS (relative to the component), INCLUDE_DIRS public.
function(idf_component_register)
  cmake_parse_arguments(_ "WHOLE_ARCHIVE" "KCONFIG;KCONFIG_PROJBUILD"
    "SRCS;SRC_DIRS;EXCLUDE_SRCS;INCLUDE_DIRS;PRIV_INCLUDE_DIRS;LDFRAGMENTS;REQUIRES;PRIV_REQUIRES;REQUIRED_IDF_TARGETS;EMBED_FILES;EMBED_TXTFILES"
    ${ARGN})
  if(__UNPARSED_ARGUMENTS OR __SRC_DIRS)
    message(FATAL_ERROR "idf build: unexpected arguments ${__UNPARSED_ARGUMENTS} ${__SRC_DIRS}")
  endif()
  set(srcs "")
  foreach(s IN LISTS __SRCS)
    get_filename_component(abs "${s}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
    if(NOT EXISTS "${abs}")
      message(FATAL_ERROR "idf build: SRCS entry ${s} does not exist")
    endif()
    list(APPEND srcs "${abs}")
  endforeach()
  foreach(d IN LISTS __INCLUDE_DIRS __PRIV_INCLUDE_DIRS)
    if(NOT IS_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/${d}")
      message(FATAL_ERROR "idf build: include dir ${d} does not exist")
    endif()
  endforeach()
  add_library(${COMPONENT_LIB} STATIC ${srcs})
  list(TRANSFORM __INCLUDE_DIRS PREPEND "${CMAKE_CURRENT_SOURCE_DIR}/")
  list(TRANSFORM __PRIV_INCLUDE_DIRS PREPEND "${CMAKE_CURRENT_SOURCE_DIR}/")
  target_include_directories(${COMPONENT_LIB} PUBLIC ${__INCLUDE_DIRS} PRIVATE ${__PRIV_INCLUDE_DIRS})
  target_compile_options(${COMPONENT_LIB} PRIVATE -std=gnu99 -Wall -Wextra -Werror)
endfunction()
set(COMPONENT_NAME imuq)
set(COMPONENT_LIB __idf_imuq)
add_subdirectory("${IMUQ_DIR}" components/imuq)
foreach(t imuq imuq_host test_quat_f32)
  if(TARGET ${t})
    message(FATAL_ERROR "idf build: the plain CMake target ${t} leaked into the IDF branch")
  endif()
endforeach()
get_target_property(opts __idf_imuq COMPILE_OPTIONS)
if(NOT "-fno-math-errno" IN_LIST opts)
  message(FATAL_ERROR "idf build: -fno-math-errno missing (${opts})")
endif()
add_executable(app main.c)
target_link_libraries(app PRIVATE __idf_imuq m)
]=])
configure_file("${CMAKE_CURRENT_LIST_DIR}/app_f32.c" "${WORK}/app/main.c" COPYONLY)
include("${CMAKE_CURRENT_LIST_DIR}/emulation_build.cmake")
imuq_emulation_build("idf build" "${WORK}" "-DIMUQ_DIR=${IMUQ_DIR}")
set(out "${IMUQ_EMULATION_OUTPUT}")
message(STATUS "idf build: component library __idf_imuq built from the same ${nwant} sources; ${out}")
