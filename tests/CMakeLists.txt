# tests/: Catch2 v2 suites by level: unit/, functional/ (the imucal command end to end),
# hil/ (the target runtime's x86 build fed by host-made streams, and the firmware under QEMU).
find_package(Catch2 2.13 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)      # tests that include Eigen or JSON without a module
find_package(nlohmann_json 3.11 REQUIRED)

add_library(imucal_catch_main STATIC catch_main.cpp)
target_link_libraries(imucal_catch_main PUBLIC Catch2::Catch2)

# What each test links: the modules it tests, i.e. the host modules (host/CMakeLists.txt) or the
# runtime whose headers it includes (a module brings the ones it depends on), and a library it
# includes directly when no module brings it. A test that only runs the `imucal` binary
# (cli_run.hpp) links none of them and is not listed.
set(IMUCAL_TEST_LINKS
  align_clock_test                   imucal::align imucal::sim
  align_train_evaluate_test          imucal::align imucal::sim nlohmann_json::nlohmann_json
  align_twistnsync_ext_test          nlohmann_json::nlohmann_json
  allan_band_end_cli_test            nlohmann_json::nlohmann_json
  allan_cli_ext_test                 imucal::sim
  allan_column_reader_test           imucal::io
  allan_confidence_ext_test          imucal::noise
  allan_deviation_test               imucal::noise
  allan_mpu6050_ext_test             nlohmann_json::nlohmann_json
  allan_ocxo_ext_test                nlohmann_json::nlohmann_json
  allan_sensor_filter_test           imucal::noise imucal::sim
  allan_simulated_fit_test           imucal::noise imucal::sim
  allan_stable32_ext_test            nlohmann_json::nlohmann_json
  allan_static_check_cli_test        nlohmann_json::nlohmann_json
  allan_tau_grid_test                imucal::noise
  avar_covariance_test               imucal::noise imucal::sim
  blob_format_freeze_test            imucal::runtime
  blob_test                          imucal::runtime
  bench_mistakes_cli_test            imucal::model
  calib_ceres_test                   imucal::calib
  calib_errors_test                  imucal::calib
  calib_methods_test                 imucal::calib
  calibrate_cli_test                 imucal::calib
  calibrate_glitch_test              imucal::calib imucal::sim
  calibrate_multi_position_cli_test  imucal::sim
  capacity_check_test                imucal::model
  cheap_sensor_calibration_test      imucal::calib imucal::sim
  csv_read_test                      imucal::io
  csv_read_two_threads_test          imucal::io
  cuyo_mpu6050_ext_test              imucal::calib
  cuyo_nominal_scale_ext_test        imucal::calib nlohmann_json::nlohmann_json
  demo_test                          imucal::demo
  error_model_test                   imucal::runtime
  eval_test                          imucal::eval
  evaluate_cli_test                  nlohmann_json::nlohmann_json
  experiment_cli_test                nlohmann_json::nlohmann_json
  experiment_config_test             imucal::experiment
  export_apply_cli_test              Eigen3::Eigen nlohmann_json::nlohmann_json
  ferraris_sigma_test                imucal::calib imucal::sim
  ferraris_test                      imucal::calib
  flicker_band_kernel_test           imucal::calib imucal::sim
  flicker_kernel_test                imucal::calib imucal::sim
  fuzz_regressions_test              imucal::model imucal::train
  hold_fit_test                      imucal::calib imucal::sim
  hold_fit_six_position_test         imucal::eval imucal::sim
  imucal_ferraris_ext_test           imucal::calib
  imutk_xsens_ext_test               imucal::calib
  input_formats_cli_test             nlohmann_json::nlohmann_json
  lsq_band_at_bound_test             imucal::calib imucal::sim
  lsq_flicker_kernel_test            imucal::calib
  model_edf_test                     imucal::noise imucal::sim
  multi_position_common_offset_test  imucal::calib imucal::sim
  multi_position_correlated_residuals_test imucal::calib imucal::sim
  multi_position_direction_dof_test  imucal::calib
  multi_position_direction_jacobian_test imucal::calib
  multi_position_gyro_start_test     imucal::calib
  multi_position_rest_warning_test   imucal::calib imucal::sim
  multi_position_session_flicker_test imucal::calib imucal::sim
  multi_position_test                imucal::calib imucal::sim
  nn_activation_test                 imucal::runtime
  nn_golden_cli_test                 nlohmann_json::nlohmann_json
  nn_hybrid_comparison_test          imucal::eval imucal::train
  nn_kernels_test                    imucal::runtime
  nn_parity_test                     imucal::model imucal::reference
  nn_runtime_no_alloc_test           imucal::runtime
  nn_runtime_test                    imucal::runtime
  noise_edf_test                     imucal::noise
  noise_fit_test                     imucal::noise
  npy_reader_test                    imucal::io
  plain_decimal_test                 imucal::io
  pose_misfit_test                   imucal::calib
  random_walk_noise_test             imucal::calib imucal::sim
  readers_any_format_test            imucal::io
  protocol_parse_test                imucal::protocol
  protocol_truth_test                imucal::protocol imucal::sim
  readers_errors_test                imucal::io
  readers_formats_test               imucal::io
  report_cli_test                    nlohmann_json::nlohmann_json
  runtime_no_alloc_test              imucal::runtime
  runtime_memory_test                imucal::runtime
  runtime_test                       imucal::model
  segments_test                      imucal::calib
  sigma_coverage_test                imucal::calib imucal::sim
  sim_bench_options_test             imucal::sim
  sim_model_test                     imucal::sim
  sim_noise_test                     imucal::sim
  sim_nonlinear_test                 imucal::sim
  sim_scenario_options_test          imucal::sim
  sim_scenario_test                  imucal::sim
  sim_spec_test                      imucal::sim
  simulate_cli_test                  imucal::sim
  simulate_stream_test               imucal::sim
  slope_readings_test                imucal::noise imucal::sim
  slot_boot_test                     imucal::runtime
  slot_power_cut_test                imucal::runtime
  static_detector_test               imucal::calib imucal::sim
  strict_inputs_cli_test             imucal::model
  strict_pairing_cli_test            imucal::eval
  temperature_fit_test               imucal::calib imucal::sim
  temperature_terms_test             imucal::model
  term_sigma_test                    imucal::noise imucal::sim
  train_cli_test                     imucal::model
  train_data_test                    imucal::train
  train_export_parity_test           imucal::reference imucal::train
  train_gradient_test                imucal::train
  train_optim_test                   imucal::train
  truth_cli_test                     nlohmann_json::nlohmann_json
  truthless_checks_test              imucal::eval imucal::sim
)

# imucal_test_links(test out_var): the libraries IMUCAL_TEST_LINKS lists for that test.
function(imucal_test_links test out)
  set(libs "")
  set(in_entry OFF)
  foreach(item ${IMUCAL_TEST_LINKS})
    if(item MATCHES "::")
      if(in_entry)
        list(APPEND libs ${item})
      endif()
    else()
      set(in_entry OFF)
      if(item STREQUAL test)
        set(in_entry ON)
      endif()
    endif()
  endforeach()
  set(${out} ${libs} PARENT_SCOPE)
endfunction()

# imucal_add_test(NAME name LABEL unit|functional|hil SOURCES a.cpp ... [LIBS ...])
# One executable per test file, registered with ctest under its label; it links LIBS and its
# IMUCAL_TEST_LINKS entry.
function(imucal_add_test)
  cmake_parse_arguments(T "" "NAME;LABEL" "SOURCES;LIBS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  imucal_test_links(${T_NAME} links)
  target_include_directories(${T_NAME} PRIVATE ${PROJECT_SOURCE_DIR}/host/src)
  target_link_libraries(${T_NAME} PRIVATE imucal_catch_main ${links} ${T_LIBS})
  target_compile_definitions(${T_NAME} PRIVATE
    IMUCAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    IMUCAL_BINARY="$<TARGET_FILE:imucal>"
    IMUCAL_EXT_DATA="${IMUCAL_EXT_DATA_DIR}"
    IMUCAL_BUILD_DIR="${CMAKE_BINARY_DIR}")
  set_target_properties(${T_NAME} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  add_test(NAME ${T_NAME} COMMAND ${T_NAME} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(${T_NAME} PROPERTIES LABELS ${T_LABEL})
  add_dependencies(${T_NAME} imucal)
endfunction()

# Real recordings with peer results live beside the project, never inside it; the tests that
# read them are registered only when the folder exists, so a clone elsewhere still passes.
get_filename_component(IMUCAL_EXT_DATA_DIR ${PROJECT_SOURCE_DIR}/../shared/data/ext ABSOLUTE)
if(EXISTS ${IMUCAL_EXT_DATA_DIR})
  set(IMUCAL_HAVE_EXT_DATA ON)
else()
  set(IMUCAL_HAVE_EXT_DATA OFF)
endif()

# Tests named *_browser_test.cpp open a page in Debian's chromium (headless): registered only when
# it is found here (bootstrap.sh installs it).
find_program(IMUCAL_CHROMIUM NAMES chromium chromium-browser)
if(NOT IMUCAL_CHROMIUM)
  message(STATUS "imucal: *_browser_test not registered (needs chromium)")
endif()

foreach(level unit functional hil)
  file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${level}/*_test.cpp)
  foreach(src ${tests})
    get_filename_component(name ${src} NAME_WE)
    # Tests named *_ext_test.cpp need ../shared/data/ext.
    if(name MATCHES "_ext_test$" AND NOT IMUCAL_HAVE_EXT_DATA)
      continue()
    endif()
    if(name MATCHES "_browser_test$" AND NOT IMUCAL_CHROMIUM)
      continue()
    endif()
    imucal_add_test(NAME ${name} LABEL ${level} SOURCES ${src})
  endforeach()
endforeach()

if(TARGET report_browser_test)
  target_compile_definitions(report_browser_test PRIVATE IMUCAL_CHROMIUM="${IMUCAL_CHROMIUM}")
endif()

# The figures the docs quote are target/firmware/budgets.txt's (firmware_budgets measures them).
add_test(NAME budget_docs
         COMMAND ${CMAKE_COMMAND} -DBUDGETS=${PROJECT_SOURCE_DIR}/target/firmware/budgets.txt
                 "-DDOCS=${PROJECT_SOURCE_DIR}/target/firmware/README.md;${PROJECT_SOURCE_DIR}/docs/nn-runtime.md"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/hil/check_budgets.cmake)
set_tests_properties(budget_docs PROPERTIES LABELS unit)

# The sources keep the project's clang-format style (.clang-format; scripts/format.sh applies it).
# Needs a git checkout (the file list) and clang-format 14, Debian 12's, which bootstrap.sh installs:
# other versions format some constructs differently.
find_program(IMUCAL_CLANG_FORMAT NAMES clang-format-14 clang-format)
if(IMUCAL_CLANG_FORMAT AND EXISTS ${PROJECT_SOURCE_DIR}/.git)
  add_test(NAME source_format COMMAND ${CMAKE_COMMAND} -E env CLANG_FORMAT=${IMUCAL_CLANG_FORMAT}
           bash ${PROJECT_SOURCE_DIR}/scripts/format.sh --check)
  set_tests_properties(source_format PROPERTIES LABELS unit)
else()
  message(STATUS "imucal: source_format test not registered (needs clang-format and a git checkout)")
endif()
