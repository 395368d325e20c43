# imuq as a Zephyr module: one zephyr library from the source lists of sources.mk (read by
# cmake/imuq_sources.cmake, as the plain CMake build does), chosen by zephyr/Kconfig.
if(CONFIG_IMUQ)
  include(${CMAKE_CURRENT_LIST_DIR}/../cmake/imuq_sources.cmake)

  set(imuq_status_src ${IMUQ_SRCS_CORE})
  list(FILTER imuq_status_src INCLUDE REGEX "(^|/)status\\.c$")
  if(CONFIG_IMUQ_FIXED_ONLY)
    set(imuq_srcs ${imuq_status_src} ${IMUQ_SRCS_FIXED} ${IMUQ_SRCS_FILTER_FIXED}
        ${IMUQ_SRCS_ROBUST_FIXED})
  else()
    set(imuq_srcs ${IMUQ_SRCS_CORE} ${IMUQ_SRCS_FIXED} ${IMUQ_SRCS_FIXED_CONV} ${IMUQ_SRCS_FILTER}
        ${IMUQ_SRCS_FILTER_FIXED} ${IMUQ_SRCS_ROBUST} ${IMUQ_SRCS_ROBUST_FIXED}
        ${IMUQ_SRCS_SENSOR} ${IMUQ_SRCS_SENSOR_FIXED})
    if(CONFIG_IMUQ_DUALQUAT)
      list(APPEND imuq_srcs ${IMUQ_SRCS_DUALQUAT})
    endif()
    if(CONFIG_IMUQ_CAN)
      list(APPEND imuq_srcs ${IMUQ_SRCS_CAN} ${IMUQ_SRCS_BUS_FIXED} ${IMUQ_SRCS_BUS_F32})
    endif()
  endif()
  list(TRANSFORM imuq_srcs PREPEND "${IMUQ_TOP}/")

  zephyr_library_named(imuq)
  zephyr_library_sources(${imuq_srcs})
  zephyr_include_directories(${IMUQ_TOP}/include)
  # sqrtf as one instruction on FPU targets; the library never reads errno
  zephyr_library_compile_options(-fno-math-errno)
endif()
