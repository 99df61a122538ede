# Cortex-M4F benchmark firmware for QEMU mps2-an386 (cross build only: configure with
# toolchains/arm-none-eabi-cortex-m4f.cmake, or `cmake --preset cortex-m4f`; the host build
# drives this as an ExternalProject, cmake/ImucalFirmware.cmake).
#
# The CPU flags come from the toolchain file (CMAKE_<LANG>_FLAGS_INIT), so every object of the
# build, the runtime libraries included, shares the hard-float ABI; the runtime's own compile flags
# (IMUCAL_FIRMWARE_OPT, sections) are cmake/ImucalEmbedded.cmake's. The link has no C++ runtime
# and no syscall stubs (-nostdlib; newlib-nano's libc only for memcpy/memset, libm, libgcc), so a
# malloc, printf, operator new or throw anywhere fails the link (DESIGN note 13); the
# imucal_link_probe_* targets demonstrate it and firmware_link_check checks the symbols with nm.
include(${CMAKE_CURRENT_SOURCE_DIR}/ImucalBlob.cmake)

set(IMUCAL_FIRMWARE_STACK_SIZE 8192 CACHE STRING "Firmware stack bytes (linker script)")
set(_ld ${CMAKE_CURRENT_SOURCE_DIR}/mps2_an386.ld)

# Compile flags of the firmware's own sources (the CPU flags are the toolchain's):
# IMUCAL_FIRMWARE_OPT (placed after the build type's flags, so it wins over Release's -O3),
# no exceptions/RTTI, one section per function/object for --gc-sections. -fno-math-errno lets
# std::isfinite/fabs stay builtins. -fstack-usage writes each object's .su (static frame sizes).
add_library(imucal_cortex_m4f INTERFACE)
target_compile_options(imucal_cortex_m4f INTERFACE
  ${IMUCAL_FIRMWARE_OPT} -ffunction-sections -fdata-sections -fno-math-errno -fstack-usage
  $<$<COMPILE_LANGUAGE:CXX>:-fno-exceptions -fno-rtti -fno-threadsafe-statics -fno-use-cxa-atexit>)
target_link_options(imucal_cortex_m4f INTERFACE
  -nostdlib -T${_ld} -Wl,--gc-sections -Wl,--defsym=IMUCAL_STACK_SIZE=${IMUCAL_FIRMWARE_STACK_SIZE})
# newlib-nano libc (string functions only get pulled in), libm, libgcc; no libnosys/librdimon,
# no libstdc++/libsupc++.
target_link_libraries(imucal_cortex_m4f INTERFACE -Wl,--start-group c_nano m gcc -Wl,--end-group)

# Board support: startup, semihosting, stack paint, SysTick, line output.
add_library(imucal_fw_board STATIC startup.c fw_support.c bench_markers.c)
target_include_directories(imucal_fw_board PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(imucal_fw_board PUBLIC imucal_cortex_m4f PRIVATE imucal_embedded_flags)
set_source_files_properties(c_api_check.c PROPERTIES COMPILE_OPTIONS "-std=c11;-pedantic-errors")

find_program(IMUCAL_ARM_SIZE NAMES arm-none-eabi-size HINTS ${_imucal_arm_bin})

# imucal_add_bench(<name> <blob.c> <symbol>): ${CMAKE_BINARY_DIR}/<name>.elf and <name>.map.
function(imucal_add_bench name blob sym)
  message(STATUS "imucal firmware: ${name}.elf with blob ${blob} (symbol ${sym})")
  get_filename_component(blob_dir ${blob} DIRECTORY)
  add_executable(${name} bench_main.cpp c_api_check.c ${blob})
  set_target_properties(${name} PROPERTIES SUFFIX .elf RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}
                        LINK_DEPENDS ${_ld})
  set_source_files_properties(${blob} PROPERTIES INCLUDE_DIRECTORIES ${blob_dir})
  target_compile_definitions(${name} PRIVATE IMUCAL_FIRMWARE_BLOB_SYMBOL=${sym})
  target_link_libraries(${name} PRIVATE imucal_runtime imucal_common imucal_fw_board imucal_embedded_flags)
  target_link_options(${name} PRIVATE -Wl,-Map=${CMAKE_BINARY_DIR}/${name}.map)
  if(IMUCAL_ARM_SIZE)
    add_custom_command(TARGET ${name} POST_BUILD
      COMMAND ${IMUCAL_ARM_SIZE} --format=berkeley $<TARGET_FILE:${name}>
      COMMENT "${name}.elf text/data/bss" VERBATIM)
  endif()
endfunction()

imucal_blob_symbol(IMUCAL_BLOB_SYM ${IMUCAL_FIRMWARE_BLOB} MAIN)
imucal_add_bench(bench ${IMUCAL_FIRMWARE_BLOB} ${IMUCAL_BLOB_SYM})
if(IMUCAL_FIRMWARE_WITH_FIXTURE)
  imucal_blob_symbol(_fixture_sym ${IMUCAL_FIXTURE_BLOB})
  imucal_add_bench(bench_fixture ${IMUCAL_FIXTURE_BLOB} ${_fixture_sym})
endif()

# bench_classical.elf: the same benchmark on a classical-only runtime, the smallest
# configuration (budgets.txt holds its runtime text): IMUCAL_RUNTIME_NN=0 (no network code), and
# the load-time code (blob parsing, load, the C API) at -Os, while the per-sample path
# (runtime_correct.cpp) keeps IMUCAL_FIRMWARE_OPT. Its own copy of common/'s parser, built so.
set(_rt ${PROJECT_SOURCE_DIR}/target/src)
set(_cm ${PROJECT_SOURCE_DIR}/common/src)
add_library(imucal_runtime_classical STATIC ${_rt}/runtime.cpp ${_rt}/runtime_c.cpp
            ${_rt}/runtime_correct.cpp ${_cm}/blob_parse.cpp ${_cm}/mat3_inverse.cpp
            ${_cm}/status_names.cpp)
target_include_directories(imucal_runtime_classical PUBLIC ${PROJECT_SOURCE_DIR}/target/include
                           ${PROJECT_SOURCE_DIR}/common/include)
target_compile_definitions(imucal_runtime_classical PRIVATE IMUCAL_RUNTIME_NN=0)
target_link_libraries(imucal_runtime_classical PRIVATE imucal_cortex_m4f imucal_embedded_flags)
set_source_files_properties(${_rt}/runtime.cpp ${_rt}/runtime_c.cpp ${_cm}/blob_parse.cpp
                            ${_cm}/mat3_inverse.cpp ${_cm}/status_names.cpp PROPERTIES COMPILE_OPTIONS -Os)
add_executable(bench_classical bench_main.cpp c_api_check.c ${IMUCAL_FIRMWARE_BLOB})
set_target_properties(bench_classical PROPERTIES SUFFIX .elf RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}
                      LINK_DEPENDS ${_ld})
get_filename_component(_classical_blob_dir ${IMUCAL_FIRMWARE_BLOB} DIRECTORY)
set_source_files_properties(${IMUCAL_FIRMWARE_BLOB} PROPERTIES INCLUDE_DIRECTORIES ${_classical_blob_dir})
target_compile_definitions(bench_classical PRIVATE IMUCAL_FIRMWARE_BLOB_SYMBOL=${IMUCAL_BLOB_SYM})
target_link_libraries(bench_classical PRIVATE imucal_runtime_classical imucal_fw_board imucal_embedded_flags)
target_link_options(bench_classical PRIVATE -Wl,-Map=${CMAKE_BINARY_DIR}/bench_classical.map)
# classical_cpp.elf: the smallest C++ firmware on that runtime (load, bind, getters, correct; no C
# API, no status texts): its map gives budgets.txt's classical_text, bench_classical.map (with the
# C API and imucal_status_name) classical_c_text.
add_executable(classical_cpp classical_cpp_main.cpp ${IMUCAL_FIRMWARE_BLOB})
set_target_properties(classical_cpp PROPERTIES SUFFIX .elf RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}
                      LINK_DEPENDS ${_ld})
target_compile_definitions(classical_cpp PRIVATE IMUCAL_FIRMWARE_BLOB_SYMBOL=${IMUCAL_BLOB_SYM})
target_link_libraries(classical_cpp PRIVATE imucal_runtime_classical imucal_fw_board imucal_embedded_flags)
target_link_options(classical_cpp PRIVATE -Wl,-Map=${CMAKE_BINARY_DIR}/classical_cpp.map)

# nn_bench.elf: the reference network model (models/golden: Eq. 2.13/2.14 + LSTM 6->16 + dense
# 16->3) per-sample cost, Runtime::correct and each activation policy (bench_nn_main.cpp; run by
# scripts/nn-firmware-bench.sh). Not named bench*.elf: its output is not bench_main's format.
set(_nn_blob ${PROJECT_SOURCE_DIR}/models/golden/imucal_reference_model_blob.c)
if(EXISTS ${_nn_blob})
  add_executable(nn_bench bench_nn_main.cpp ${_nn_blob})
  set_target_properties(nn_bench PROPERTIES SUFFIX .elf RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}
                        LINK_DEPENDS ${_ld})
  target_include_directories(nn_bench PRIVATE ${PROJECT_SOURCE_DIR}/models/golden)
  target_link_libraries(nn_bench PRIVATE imucal_runtime imucal_common imucal_fw_board imucal_embedded_flags)
  target_link_options(nn_bench PRIVATE -Wl,-Map=${CMAKE_BINARY_DIR}/nn_bench.map)
endif()

# slots_check.elf: the A/B calibration slots (imucal/slots.h) from C on a RAM-backed NOR flash,
# with the main blob (slots_main.c; run and nm-checked by cmake/ImucalFirmware.cmake).
add_executable(slots_check slots_main.c ${IMUCAL_FIRMWARE_BLOB})
set_target_properties(slots_check PROPERTIES SUFFIX .elf RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}
                      LINK_DEPENDS ${_ld})
set_source_files_properties(slots_main.c PROPERTIES COMPILE_OPTIONS "-std=c11;-pedantic-errors")
target_compile_definitions(slots_check PRIVATE IMUCAL_FIRMWARE_BLOB_SYMBOL=${IMUCAL_BLOB_SYM})
target_link_libraries(slots_check PRIVATE imucal_runtime imucal_common imucal_fw_board imucal_embedded_flags)

# Link probes (not built by default): each references one thing the embedded subset forbids and
# must fail to link. tests/hil/run_link_probe.cmake builds them and expects the undefined symbol.
foreach(probe malloc printf new throw)
  add_executable(imucal_link_probe_${probe} EXCLUDE_FROM_ALL link_probe.cpp)
  set_target_properties(imucal_link_probe_${probe} PROPERTIES SUFFIX .elf)
  target_compile_definitions(imucal_link_probe_${probe} PRIVATE IMUCAL_LINK_PROBE_${probe})
  target_link_libraries(imucal_link_probe_${probe} PRIVATE imucal_fw_board)
endforeach()
