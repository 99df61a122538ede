# fuzz/: libFuzzer targets for every parser of untrusted input (docs/fuzzing.md). Built only with
# -DIMUCAL_FUZZ=ON (clang; the whole build is then ASan + UBSan + coverage, cmake/ImucalSanitize.cmake):
#   fuzz_blob              common/ blob_parse(), blob_write() round trip, target runtime load() + correct()
#   fuzz_recording         every recording reader (format byte: csv imutk imucal cuyo xsens euroc column)
#   fuzz_calibration_json  calibration JSON -> Calibration -> JSON round trip -> blob
#   fuzz_model_json        model JSON -> Model -> JSON round trip -> blob -> runtime loader
#   fuzz_train_config      training config JSON -> TrainConfig
# Seed corpora: fuzz_seeds writes them into ${CMAKE_BINARY_DIR}/fuzz/seeds/<target>/ at build time
# from models/ and the test fixtures. ctest: one bounded smoke run per target (label fuzz,
# IMUCAL_FUZZ_SMOKE_RUNS executions each, seeds first); long runs: scripts/fuzz.sh.
set(IMUCAL_FUZZ_SMOKE_RUNS 5000 CACHE STRING "libFuzzer -runs of each ctest smoke run")

set(_fuzz_seeds ${CMAKE_BINARY_DIR}/fuzz/seeds)
add_executable(fuzz_seeds make_seeds.cpp)
target_include_directories(fuzz_seeds PRIVATE ${PROJECT_SOURCE_DIR}/host/src)
target_compile_definitions(fuzz_seeds PRIVATE IMUCAL_BINARY="")
target_link_libraries(fuzz_seeds PRIVATE imucal::model)
add_custom_command(OUTPUT ${_fuzz_seeds}/.stamp
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${_fuzz_seeds}
  COMMAND fuzz_seeds ${PROJECT_SOURCE_DIR} ${_fuzz_seeds}
  COMMAND ${CMAKE_COMMAND} -E touch ${_fuzz_seeds}/.stamp
  DEPENDS fuzz_seeds ${PROJECT_SOURCE_DIR}/docs/training.md
  COMMENT "fuzz: seed corpora from models/ and the test fixtures")
add_custom_target(fuzz_seed_corpora DEPENDS ${_fuzz_seeds}/.stamp)

# imucal_fuzz_target(NAME SEEDS LIBS...): executable fuzz_NAME, seeds from seeds/SEEDS, smoke test.
function(imucal_fuzz_target name seeds)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR}/host/src)
  target_compile_options(fuzz_${name} PRIVATE -Wall -Wextra)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN})
  add_dependencies(fuzz_${name} fuzz_seed_corpora)
  add_test(NAME fuzz_${name}_smoke
           COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:fuzz_${name}> -DSEEDS=${_fuzz_seeds}/${seeds}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/smoke/${name} -DRUNS=${IMUCAL_FUZZ_SMOKE_RUNS}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/smoke.cmake)
  set_tests_properties(fuzz_${name}_smoke PROPERTIES LABELS fuzz TIMEOUT 600)
endfunction()

imucal_fuzz_target(blob blob imucal::runtime)
imucal_fuzz_target(recording recording imucal::io)
imucal_fuzz_target(calibration_json calibration_json imucal::model)
imucal_fuzz_target(model_json model_json imucal::model)
# The training config reader alone (train/config.cpp, and loss.cpp for parse_loss), not the whole
# train module with the simulator, the calibrations and Ceres, which it does not call.
imucal_fuzz_target(train_config train_config imucal::model)
target_sources(fuzz_train_config PRIVATE ${PROJECT_SOURCE_DIR}/host/src/train/config.cpp
                                         ${PROJECT_SOURCE_DIR}/host/src/train/loss.cpp)
