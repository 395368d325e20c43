# imuq_emulation_build(WHAT WORK ARGS...): configures the generated project WORK/app into
# WORK/build with ARGS (-D options), builds it, and runs WORK/build/app when the project made
# one; stops with a FATAL_ERROR naming WHAT on any failure. IMUQ_EMULATION_OUTPUT receives the
# app's output (empty without an app). Used by idf_check.cmake and zephyr_check.cmake.
function(imuq_emulation_build what work)
  execute_process(COMMAND "${CMAKE_COMMAND}" -S "${work}/app" -B "${work}/build" ${ARGN}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what}: configure failed\n${out}")
  endif()
  execute_process(COMMAND "${CMAKE_COMMAND}" --build "${work}/build" -j 2
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what}: build failed\n${out}")
  endif()
  set(out "")
  if(EXISTS "${work}/build/app")
    execute_process(COMMAND "${work}/build/app" RESULT_VARIABLE rc OUTPUT_VARIABLE out)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "${what}: the app failed (${rc}): ${out}")
    endif()
    string(STRIP "${out}" out)
  endif()
  set(IMUQ_EMULATION_OUTPUT "${out}" PARENT_SCOPE)
endfunction()
