# ctest smoke run of one fuzz target: cmake -DFUZZER=exe -DSEEDS=dir -DWORK=dir -DRUNS=n -P smoke.cmake
# Runs the seeds, then RUNS mutations (fixed seed, so the run is the same every time); new inputs
# go to WORK (emptied first), never into the seed corpus. Fails on any libFuzzer finding.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/corpus ${WORK}/artifacts)
execute_process(
  COMMAND ${FUZZER} -runs=${RUNS} -seed=1 -timeout=10 -rss_limit_mb=2048 -print_final_stats=1
          -artifact_prefix=${WORK}/artifacts/ ${WORK}/corpus ${SEEDS}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "fuzz smoke run failed (exit ${rc}); the input that failed is in ${WORK}/artifacts/")
endif()
