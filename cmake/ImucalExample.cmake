# examples/firmware-c as ctest tests (included by the top CMakeLists.txt in the host build):
# the integration a firmware project does, done twice, run under QEMU (docs/firmware.md).
#   firmware_c_example_blob_fresh       the example's checked-in blob C array equals a fresh
#                                       `imucal export --c-array` of models/xsens-mti-g-710-default.cal.json
#   export_c_array_compilers            an exported C array compiles as C89/C99/C11 and C++11/C++17
#                                       (gcc, g++, clang when present) and is 4-byte aligned
#   package_runtime_only_host           -DIMUCAL_BUILD_HOST=OFF with every host package unfindable,
#                                       cmake --install, a C consumer through find_package runs
# With arm-none-eabi-gcc/g++ and qemu-system-arm (label hil; skipped with a message otherwise):
#   firmware_c_example_install          runtime-only cross build (no host package findable) +
#                                       cmake --install into build/firmware-c-example/prefix
#   firmware_c_example_find_package     the example through find_package(imucal) from that prefix,
#   firmware_c_example_add_subdirectory and through add_subdirectory(imucal): each built, run on
#                                       QEMU mps2-an386, output checked, samples compared with the
#                                       x86 runtime (tests/hil/example_parity.cpp)
#   firmware_c_example_refusals         unknown component, soft-float consumer (configure), the same
#                                       with the check off (link), no CPU flags (configure): each refused
set(_ex_src ${PROJECT_SOURCE_DIR}/examples/firmware-c)
set(_ex_work ${CMAKE_BINARY_DIR}/firmware-c-example)
set(_ex_hil ${PROJECT_SOURCE_DIR}/tests/hil)

add_test(NAME firmware_c_example_blob_fresh
         COMMAND ${CMAKE_COMMAND} -DIMUCAL=$<TARGET_FILE:imucal>
                 -DCAL=${PROJECT_SOURCE_DIR}/models/xsens-mti-g-710-default.cal.json -DREF_DIR=${_ex_src}
                 -DOUT_DIR=${_ex_work}/fresh-blob -P ${_ex_hil}/check_example_blob.cmake)
set_tests_properties(firmware_c_example_blob_fresh PROPERTIES LABELS hil TIMEOUT 60)

find_program(IMUCAL_CLANG clang)
find_program(IMUCAL_CLANGXX clang++)
add_test(NAME export_c_array_compilers
         COMMAND ${CMAKE_COMMAND} -DIMUCAL=$<TARGET_FILE:imucal>
                 -DCAL=${PROJECT_SOURCE_DIR}/models/xsens-mti-g-710-default.cal.json
                 -DCC=${CMAKE_C_COMPILER} -DCXX=${CMAKE_CXX_COMPILER} -DCLANG=${IMUCAL_CLANG}
                 -DCLANGXX=${IMUCAL_CLANGXX} -DWORK=${_ex_work}/c-array
                 -P ${PROJECT_SOURCE_DIR}/tests/functional/check_c_array_compilers.cmake)
set_tests_properties(export_c_array_compilers PROPERTIES LABELS functional TIMEOUT 60)

add_test(NAME package_runtime_only_host
         COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DWORK=${_ex_work}/host-package
                 -DCC=${CMAKE_C_COMPILER} -DCXX=${CMAKE_CXX_COMPILER}
                 -P ${PROJECT_SOURCE_DIR}/tests/functional/run_package_host.cmake)
set_tests_properties(package_runtime_only_host PROPERTIES LABELS functional TIMEOUT 300)

if(NOT IMUCAL_FIRMWARE)
  message(STATUS "imucal firmware-c example: disabled (IMUCAL_FIRMWARE=OFF); firmware_c_example_* not registered")
  return()
endif()
find_program(IMUCAL_ARM_GCC arm-none-eabi-gcc)
find_program(IMUCAL_ARM_GXX arm-none-eabi-g++)
find_program(IMUCAL_QEMU_ARM qemu-system-arm)
if(NOT (IMUCAL_ARM_GCC AND IMUCAL_ARM_GXX AND IMUCAL_QEMU_ARM))
  message(STATUS "imucal firmware-c example: skipped, needs arm-none-eabi-gcc, arm-none-eabi-g++ and "
                 "qemu-system-arm (install gcc-arm-none-eabi, libnewlib-arm-none-eabi, qemu-system-arm); "
                 "the firmware_c_example_* hil tests are not registered")
  return()
endif()

# The x86 side of the comparison: the same blob C array, the runtime's C API.
add_executable(example_parity ${_ex_hil}/example_parity.cpp ${_ex_src}/imucal_example_blob.c)
target_include_directories(example_parity PRIVATE ${_ex_hil} ${_ex_src})
target_link_libraries(example_parity PRIVATE imucal_runtime)
set_target_properties(example_parity PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

set(_ex_toolchain ${PROJECT_SOURCE_DIR}/toolchains/arm-none-eabi-cortex-m4f.cmake)
set(_ex_args -DSRC=${PROJECT_SOURCE_DIR} -DWORK=${_ex_work} -DTOOLCHAIN=${_ex_toolchain})
add_test(NAME firmware_c_example_install
         COMMAND ${CMAKE_COMMAND} -DMODE=install ${_ex_args} -P ${_ex_hil}/run_firmware_example.cmake)
set_tests_properties(firmware_c_example_install PROPERTIES FIXTURES_SETUP imucal_example_prefix)
foreach(mode find_package add_subdirectory)
  add_test(NAME firmware_c_example_${mode}
           COMMAND ${CMAKE_COMMAND} -DMODE=${mode} ${_ex_args} -DQEMU=${IMUCAL_QEMU_ARM}
                   -DPARITY=$<TARGET_FILE:example_parity> -P ${_ex_hil}/run_firmware_example.cmake)
endforeach()
set_tests_properties(firmware_c_example_find_package PROPERTIES FIXTURES_REQUIRED imucal_example_prefix)
add_test(NAME firmware_c_example_refusals
         COMMAND ${CMAKE_COMMAND} ${_ex_args} -P ${_ex_hil}/run_package_refusals.cmake)
set_tests_properties(firmware_c_example_refusals PROPERTIES FIXTURES_REQUIRED imucal_example_prefix)
set_tests_properties(firmware_c_example_install firmware_c_example_find_package
                     firmware_c_example_add_subdirectory firmware_c_example_refusals
                     PROPERTIES LABELS hil TIMEOUT 300)
