# Zephyr check of zephyr/CMakeLists.txt without Zephyr: the zephyr_library_* functions a
# module uses, emulated on the host compiler, and one Kconfig configuration.
#   cmake -DIMUQ_DIR=<top> -DWORK=<dir> -DCONFIG_CMAKE=<file> -DAPP=<app_f32.c|app_q30.c>
#         -P test/cmake/zephyr_check.cmake
# CONFIG_CMAKE holds set(CONFIG_<NAME> y) lines (written by test/tools/check_zephyr_module.py
# from kconfiglib's evaluation of zephyr/Kconfig). Zephyr's build adds a module's cmake folder
# with add_subdirectory after its own project(); so does this emulation, builds the library
# and links APP against it. WORK/sources.txt receives the library's sources (checked by the
# Python script against sources.mk); without CONFIG_IMUQ no library may appear.
cmake_minimum_required(VERSION 3.16)
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}/app")
file(WRITE "${WORK}/app/CMakeLists.txt" [=[
cmake_minimum_required(VERSION 3.16)
project(zephyr_emulation C)
include("${CONFIG_CMAKE}")
# What Zephyr's extensions.cmake gives a module, reduced: zephyr_interface carries the global
# include paths, each zephyr library is a static library linked into the application.
add_library(zephyr_interface INTERFACE)
macro(zephyr_library_named name)
  set(ZEPHYR_CURRENT_LIBRARY ${name})
  add_library(${name} STATIC "")
  target_link_libraries(${name} PUBLIC zephyr_interface)
  set_property(GLOBAL APPEND PROPERTY ZEPHYR_LIBS ${name})
endmacro()
function(zephyr_library_sources)
  foreach(s IN LISTS ARGN)
    if(NOT IS_ABSOLUTE "${s}" OR NOT EXISTS "${s}")
      message(FATAL_ERROR "zephyr_library_sources: ${s} is not an existing absolute path")
    endif()
  endforeach()
  target_sources(${ZEPHYR_CURRENT_LIBRARY} PRIVATE ${ARGN})
endfunction()
function(zephyr_include_directories)
  target_include_directories(zephyr_interface INTERFACE ${ARGN})
endfunction()
function(zephyr_library_include_directories)
  target_include_directories(${ZEPHYR_CURRENT_LIBRARY} PRIVATE ${ARGN})
endfunction()
function(zephyr_library_compile_options)
  target_compile_options(${ZEPHYR_CURRENT_LIBRARY} PRIVATE ${ARGN})
endfunction()
add_subdirectory("${IMUQ_DIR}/zephyr" modules/imuq)
get_property(libs GLOBAL PROPERTY ZEPHYR_LIBS)
if(CONFIG_IMUQ)
  if(NOT libs STREQUAL "imuq")
    message(FATAL_ERROR "zephyr emulation: expected one library imuq, got '${libs}'")
  endif()
  get_target_property(srcs imuq SOURCES)
  file(WRITE "${WORK}/sources.txt" "${srcs}")
  get_target_property(opts imuq COMPILE_OPTIONS)
  if(NOT "-fno-math-errno" IN_LIST opts)
    message(FATAL_ERROR "zephyr emulation: -fno-math-errno missing")
  endif()
  target_compile_options(imuq PRIVATE -std=c99 -Wall -Wextra -Werror)
  add_executable(app "${APP}")
  target_link_libraries(app PRIVATE imuq zephyr_interface m)
elseif(libs)
  message(FATAL_ERROR "zephyr emulation: CONFIG_IMUQ is off but the module added '${libs}'")
endif()
]=])
include("${CMAKE_CURRENT_LIST_DIR}/emulation_build.cmake")
imuq_emulation_build("zephyr emulation" "${WORK}" "-DIMUQ_DIR=${IMUQ_DIR}"
  "-DCONFIG_CMAKE=${CONFIG_CMAKE}" "-DWORK=${WORK}" "-DAPP=${CMAKE_CURRENT_LIST_DIR}/${APP}")
if(IMUQ_EMULATION_OUTPUT)
  message(STATUS "zephyr emulation: ${IMUQ_EMULATION_OUTPUT}")
endif()
