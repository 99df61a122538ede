# Cortex-M4F firmware as a sub-build of the host build, and its hil tests (included by the top
# CMakeLists.txt in the host configuration only).
#
# When arm-none-eabi-gcc/g++ and qemu-system-arm are installed, an ExternalProject configures this
# same source tree with toolchains/arm-none-eabi-cortex-m4f.cmake (Release) in
# ${CMAKE_BINARY_DIR}/firmware and builds target/firmware's bench.elf, rebuilt on every build. ctest
# tests (label hil):
#   firmware_link_check        nm: no malloc/free, _sbrk/_write stubs, printf, operator new,
#                              __cxa_throw, __cxa_allocate_exception... in bench.elf
#   firmware_slots_qemu        slots_check.elf (A/B calibration slots from C) under QEMU; and
#   firmware_slots_link_check  the nm check on it
#   firmware_link_rejects_*    a probe using malloc / printf / operator new / __cxa_throw must fail
#                              to link with the firmware's link rules
#   firmware_qemu_bench        bench.elf on QEMU mps2-an386 with -icount: text/data/bss, runtime
#                              size, stack, instructions per sample; output kept for the next test
#   firmware_parity            the same blob and stream through the x86 imucal::Runtime, compared
#                              with the firmware's corrected samples (tests/hil/firmware_parity.cpp)
#   nn_firmware_parity         nn_bench.elf (the reference network) under QEMU against the x86
#                              runtime (tests/hil/nn_firmware_parity.cpp)
#   firmware_insn_count        the TCG-plugin count (../shared/tools/qemu-insn-count/count.sh)
#                              agrees with SysTick; only when that tool and a host gcc exist
#   *_fixture                  the same three for bench_fixture.elf (tests/hil/fixture_blob.c),
#                              when the main blob is another one (models/...)
#   firmware_fixture_blob_fresh  tests/hil/fixture_blob.c equals a fresh blob_write() export
# Without the ARM tools the firmware tests are skipped with a message. -DIMUCAL_FIRMWARE=OFF
# skips the sub-build altogether.
option(IMUCAL_FIRMWARE "Build the Cortex-M4F firmware (needs arm-none-eabi-gcc, qemu-system-arm)" ON)
set(IMUCAL_FIRMWARE_OPT -O2 CACHE STRING "Optimisation flag of the Cortex-M4F sub-build (-O2, -O3, -Os)")

set(_fw_hil ${PROJECT_SOURCE_DIR}/tests/hil)
set(_fw_tests_dir ${CMAKE_BINARY_DIR}/tests)

# The fixture generator and its freshness check need only the host compiler.
add_executable(fixture_blob_gen ${_fw_hil}/fixture_blob_gen.cpp)
target_link_libraries(fixture_blob_gen PRIVATE imucal_common)
set_target_properties(fixture_blob_gen PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${_fw_tests_dir})
add_test(NAME firmware_fixture_blob_fresh
         COMMAND ${CMAKE_COMMAND} -DGEN=$<TARGET_FILE:fixture_blob_gen> -DREF=${_fw_hil}/fixture_blob.c
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/fixture_blob.fresh.c -P ${_fw_hil}/check_fixture_blob.cmake)
set_tests_properties(firmware_fixture_blob_fresh PROPERTIES LABELS hil)

if(NOT IMUCAL_FIRMWARE)
  message(STATUS "imucal firmware: disabled (IMUCAL_FIRMWARE=OFF)")
  return()
endif()

find_program(IMUCAL_ARM_GCC arm-none-eabi-gcc)
find_program(IMUCAL_ARM_GXX arm-none-eabi-g++)
find_program(IMUCAL_ARM_NM arm-none-eabi-nm)
find_program(IMUCAL_ARM_SIZE arm-none-eabi-size)
find_program(IMUCAL_QEMU_ARM qemu-system-arm)
set(_fw_missing "")
foreach(tool IMUCAL_ARM_GCC IMUCAL_ARM_GXX IMUCAL_ARM_NM IMUCAL_ARM_SIZE IMUCAL_QEMU_ARM)
  if(NOT ${tool})
    list(APPEND _fw_missing ${tool})
  endif()
endforeach()
if(_fw_missing)
  message(STATUS "imucal firmware: skipped, not found: ${_fw_missing} (install gcc-arm-none-eabi, "
                 "libnewlib-arm-none-eabi, qemu-system-arm); the firmware_* hil tests are not registered")
  return()
endif()

include(ExternalProject)
include(${PROJECT_SOURCE_DIR}/target/firmware/ImucalBlob.cmake)
imucal_blob_symbol(_fw_blob_sym ${IMUCAL_FIRMWARE_BLOB} MAIN)
message(STATUS "imucal firmware: Cortex-M4F sub-build in ${CMAKE_BINARY_DIR}/firmware, "
               "blob ${IMUCAL_FIRMWARE_BLOB} (${_fw_blob_sym})")

# Firmware variants: bench (the main blob) and, when the main blob is not the fixture,
# bench_fixture (tests/hil/fixture_blob.c: g-sensitivity and saturation flags exercised too).
set(_fw_variants bench)
set(_fw_blob_bench ${IMUCAL_FIRMWARE_BLOB})
set(_fw_sym_bench ${_fw_blob_sym})
set(_fw_suffix_bench "")
if(IMUCAL_FIRMWARE_WITH_FIXTURE)
  list(APPEND _fw_variants bench_fixture)
  set(_fw_blob_bench_fixture ${IMUCAL_FIXTURE_BLOB})
  imucal_blob_symbol(_fw_sym_bench_fixture ${IMUCAL_FIXTURE_BLOB})
  set(_fw_suffix_bench_fixture _fixture)
endif()

set(_fw_dir ${CMAKE_BINARY_DIR}/firmware)
set(_fw_byproducts "")
foreach(v ${_fw_variants})
  list(APPEND _fw_byproducts ${_fw_dir}/${v}.elf ${_fw_dir}/${v}.map)
endforeach()
list(APPEND _fw_byproducts ${_fw_dir}/slots_check.elf)
ExternalProject_Add(imucal_firmware
  SOURCE_DIR ${PROJECT_SOURCE_DIR}
  BINARY_DIR ${_fw_dir}
  PREFIX ${CMAKE_BINARY_DIR}/firmware-ep
  CMAKE_ARGS
    -DCMAKE_TOOLCHAIN_FILE=${PROJECT_SOURCE_DIR}/toolchains/arm-none-eabi-cortex-m4f.cmake
    -DCMAKE_BUILD_TYPE=Release
    -DIMUCAL_FIRMWARE_BLOB_C=${IMUCAL_FIRMWARE_BLOB}
    -DIMUCAL_FIRMWARE_BLOB_SYMBOL=${_fw_blob_sym}
    -DIMUCAL_FIRMWARE_OPT=${IMUCAL_FIRMWARE_OPT}
    -DIMUCAL_MAX_NN_WIDTH=${IMUCAL_MAX_NN_WIDTH}
    -DIMUCAL_MAX_NN_WEIGHTS=${IMUCAL_MAX_NN_WEIGHTS}
    -DIMUCAL_MAX_BLOB_BYTES=${IMUCAL_MAX_BLOB_BYTES}
  BUILD_ALWAYS ON
  INSTALL_COMMAND ""
  BUILD_BYPRODUCTS ${_fw_byproducts})

add_test(NAME firmware_link_check
         COMMAND ${CMAKE_COMMAND} -DNM=${IMUCAL_ARM_NM} -DELF=${_fw_dir}/bench.elf
                 -P ${_fw_hil}/check_firmware_symbols.cmake)
set_tests_properties(firmware_link_check PROPERTIES LABELS hil TIMEOUT 180)
# The A/B slots from C on the firmware (target/firmware/slots_main.c): run under QEMU, and the
# same nm check as bench.elf (the slot code linked with the firmware's no-syscall rules).
add_test(NAME firmware_slots_qemu
         COMMAND ${CMAKE_COMMAND} -DQEMU=${IMUCAL_QEMU_ARM} -DELF=${_fw_dir}/slots_check.elf
                 -P ${_fw_hil}/run_firmware_slots.cmake)
add_test(NAME firmware_slots_link_check
         COMMAND ${CMAKE_COMMAND} -DNM=${IMUCAL_ARM_NM} -DELF=${_fw_dir}/slots_check.elf
                 -P ${_fw_hil}/check_firmware_symbols.cmake)
set_tests_properties(firmware_slots_qemu firmware_slots_link_check PROPERTIES LABELS hil TIMEOUT 180)
foreach(probe malloc printf new throw)
  add_test(NAME firmware_link_rejects_${probe}
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${_fw_dir} -DPROBE=${probe}
                   -P ${_fw_hil}/run_link_probe.cmake)
  set_tests_properties(firmware_link_rejects_${probe} PROPERTIES LABELS hil TIMEOUT 180
                       RESOURCE_LOCK imucal_firmware_build)
endforeach()

# The network path on the firmware against the x86 runtime (tests/hil/nn_firmware_parity.cpp):
# nn_bench.elf under QEMU, registered here so that it exists exactly when the firmware does.
imucal_add_test(NAME nn_firmware_parity LABEL hil SOURCES ${_fw_hil}/nn_firmware_parity.cpp LIBS imucal::runtime)
add_dependencies(nn_firmware_parity imucal_firmware)
set_tests_properties(nn_firmware_parity PROPERTIES TIMEOUT 600)

# The guarded budgets (target/firmware/budgets.txt): memory, runtime text, stack and instructions
# per sample of every configuration measured under QEMU; fails on growth above 3 %.
add_test(NAME firmware_budgets
         COMMAND ${CMAKE_COMMAND} -DBUDGETS=${PROJECT_SOURCE_DIR}/target/firmware/budgets.txt
                 -DQEMU=${IMUCAL_QEMU_ARM} -DFW_DIR=${_fw_dir} -P ${_fw_hil}/check_budgets.cmake)
set_tests_properties(firmware_budgets PROPERTIES LABELS hil TIMEOUT 600)

get_filename_component(_fw_count_sh ${PROJECT_SOURCE_DIR}/../shared/tools/qemu-insn-count/count.sh ABSOLUTE)
find_program(IMUCAL_HOST_GCC gcc)
find_program(IMUCAL_BASH bash)
if(NOT (EXISTS ${_fw_count_sh} AND IMUCAL_HOST_GCC AND IMUCAL_BASH))
  message(STATUS "imucal firmware: firmware_insn_count not registered (needs ${_fw_count_sh}, gcc, bash)")
endif()

foreach(v ${_fw_variants})
  set(sfx ${_fw_suffix_${v}})
  set(elf ${_fw_dir}/${v}.elf)
  set(out ${_fw_dir}/${v}_output.txt)
  # x86 side of the parity test: the same blob C array, the same stream header.
  set(exe firmware_parity${sfx})
  add_executable(${exe} ${_fw_hil}/firmware_parity.cpp ${_fw_blob_${v}})
  get_filename_component(blob_dir ${_fw_blob_${v}} DIRECTORY)
  target_include_directories(${exe} PRIVATE ${PROJECT_SOURCE_DIR}/target/firmware ${blob_dir})
  target_compile_definitions(${exe} PRIVATE IMUCAL_FIRMWARE_BLOB_SYMBOL=${_fw_sym_${v}})
  target_link_libraries(${exe} PRIVATE imucal_runtime imucal_common)
  set_target_properties(${exe} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${_fw_tests_dir})
  add_dependencies(${exe} imucal_firmware)  # one target builds both sides of the test

  add_test(NAME firmware_qemu_bench${sfx}
           COMMAND ${CMAKE_COMMAND} -DQEMU=${IMUCAL_QEMU_ARM} -DELF=${elf} -DSIZE=${IMUCAL_ARM_SIZE}
                   -DMAP=${_fw_dir}/${v}.map -DOUT=${out} -P ${_fw_hil}/run_firmware_bench.cmake)
  add_test(NAME firmware_parity${sfx} COMMAND ${exe} ${out})
  set_tests_properties(firmware_qemu_bench${sfx} firmware_parity${sfx} PROPERTIES
                       LABELS hil TIMEOUT 180)
  set_tests_properties(firmware_qemu_bench${sfx} PROPERTIES FIXTURES_SETUP imucal_firmware_output${sfx})
  set_tests_properties(firmware_parity${sfx} PROPERTIES FIXTURES_REQUIRED imucal_firmware_output${sfx})
  # Cross-check with the instruction-counting TCG plugin, when the shared tool is beside the project.
  if(EXISTS ${_fw_count_sh} AND IMUCAL_HOST_GCC AND IMUCAL_BASH)
    add_test(NAME firmware_insn_count${sfx}
             COMMAND ${CMAKE_COMMAND} -DCOUNT_SH=${_fw_count_sh} -DELF=${elf} -DBENCH_OUT=${out}
                     -DOUT_DIR=${_fw_dir}/insn-count${sfx} -P ${_fw_hil}/run_insn_count.cmake)
    set_tests_properties(firmware_insn_count${sfx} PROPERTIES LABELS hil TIMEOUT 180
                         FIXTURES_REQUIRED imucal_firmware_output${sfx})
  endif()
endforeach()
