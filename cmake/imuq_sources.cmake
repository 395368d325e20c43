# Reads the "NAME := files" lines of sources.mk (the source lists the Makefile uses) into CMake
# variables of the same name, paths relative to the top of imuq, and sets IMUQ_LIB_SRCS (every
# library source) and IMUQ_TOP (the top folder). Included by CMakeLists.txt (the plain CMake
# build and its ESP-IDF branch, also in IDF's script-mode early expansion) and by
# zephyr/CMakeLists.txt, so that every build compiles the same files.
get_filename_component(IMUQ_TOP "${CMAKE_CURRENT_LIST_DIR}/.." ABSOLUTE)
if(NOT CMAKE_SCRIPT_MODE_FILE)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${IMUQ_TOP}/sources.mk")
endif()
file(STRINGS "${IMUQ_TOP}/sources.mk" _imuq_lines REGEX "^IMUQ_[A-Z0-9_]+ *:=")
foreach(_line IN LISTS _imuq_lines)
  string(REGEX MATCH "^(IMUQ_[A-Z0-9_]+) *:= *(.*)$" _m "${_line}")
  string(STRIP "${CMAKE_MATCH_2}" _val)
  if(_val STREQUAL "")
    set(${CMAKE_MATCH_1} "")
  else()
    string(REGEX REPLACE " +" ";" ${CMAKE_MATCH_1} "${_val}")
  endif()
endforeach()

set(IMUQ_LIB_SRCS
  ${IMUQ_SRCS_CORE} ${IMUQ_SRCS_DUALQUAT} ${IMUQ_SRCS_FIXED} ${IMUQ_SRCS_FIXED_CONV}
  ${IMUQ_SRCS_FILTER} ${IMUQ_SRCS_FILTER_FIXED} ${IMUQ_SRCS_ROBUST} ${IMUQ_SRCS_ROBUST_FIXED}
  ${IMUQ_SRCS_CAN} ${IMUQ_SRCS_SENSOR} ${IMUQ_SRCS_SENSOR_FIXED} ${IMUQ_SRCS_BUS_FIXED} ${IMUQ_SRCS_BUS_F32})
