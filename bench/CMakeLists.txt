# bench/: printed benchmarks (not ctest tests). Build: cmake --build build --target allan_bench,
# run: build/bin/allan_bench [samples per axis, default 1e7].
add_executable(allan_bench allan_bench.cpp)
target_link_libraries(allan_bench PRIVATE imucal::noise)
target_compile_options(allan_bench PRIVATE -Wall -Wextra)

# nn_bench: ns per sample of the runtime on the reference model (models/golden), x86;
# `nn_bench --activations` sweeps every float for the fast activations' error.
add_executable(nn_bench nn_bench.cpp)
target_link_libraries(nn_bench PRIVATE imucal::model imucal::reference)
target_compile_options(nn_bench PRIVATE -Wall -Wextra)
target_compile_definitions(nn_bench PRIVATE IMUCAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(train_bench train_bench.cpp)  # training time per epoch: LSTM 3->16 Adam, FNN 60 LM
target_link_libraries(train_bench PRIVATE imucal::train)
# sigma_coverage: Monte Carlo coverage of every reported 1-sigma (six-position, rate-test, lsq,
# multi-position) over seeds with the full noise model; `sigma_coverage [SEEDS] [PRESETS] [--white]`.
add_executable(sigma_coverage sigma_coverage.cpp)
target_link_libraries(sigma_coverage PRIVATE imucal::calib imucal::sim imucal::noise)
target_compile_options(sigma_coverage PRIVATE -Wall -Wextra)
# align_bench: the 20-seed, 30 min simulated alignment sweep of docs/align.md (worst / RMS offset
# and skew error); `align_bench [seeds] [duration_scale]`.
add_executable(align_bench align_bench.cpp)
target_link_libraries(align_bench PRIVATE imucal::align imucal::sim)
target_include_directories(align_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit)
target_compile_options(align_bench PRIVATE -Wall -Wextra)
# read_bench: MB/s and peak RSS of reading a csv recording through the one reader;
# `read_bench --make FILE ROWS [COLS]` writes a test file, `read_bench FILE [repeats]` reads it.
add_executable(read_bench read_bench.cpp)
target_link_libraries(read_bench PRIVATE imucal::io)
target_compile_options(read_bench PRIVATE -Wall -Wextra)
# multi_position_bench: CPU and wall time of calibrate_multi_position on imu_tk's Xsens data and of
# its gyro start-value scan; `multi_position_bench [DIR of xsens_*.mat] [repeats]`.
add_executable(multi_position_bench multi_position_bench.cpp)
target_link_libraries(multi_position_bench PRIVATE imucal::calib)
target_compile_options(multi_position_bench PRIVATE -Wall -Wextra)
target_compile_definitions(multi_position_bench PRIVATE IMUCAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
