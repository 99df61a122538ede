# examples/firmware-c: a C firmware for QEMU mps2-an386 (Cortex-M4F) that corrects its IMU's samples
# with the imucal runtime; the integration template of docs/firmware.md.
#
# Configure with a toolchain file that sets the CPU flags for every object (imucal's does) and
# take the runtime either from an install prefix or from imucal's source tree:
#   cmake -S examples/firmware-c -B build/fw-c \
#         -DCMAKE_TOOLCHAIN_FILE=<imucal>/toolchains/arm-none-eabi-cortex-m4f.cmake \
#         -DCMAKE_PREFIX_PATH=<prefix>        # find_package(imucal): a cross build + cmake --install
#     or  -DIMUCAL_SOURCE_DIR=<imucal>        # add_subdirectory(imucal)
#   cmake --build build/fw-c
#   qemu-system-arm -M mps2-an386 -cpu cortex-m4 -nographic -monitor none -serial none \
#         -chardev stdio,id=semi0 -semihosting-config enable=on,target=native,chardev=semi0 \
#         -kernel build/fw-c/imucal_example.elf
cmake_minimum_required(VERSION 3.25)
# CXX: the runtime is compiled C++ and CMake links its users with the C++ driver; nothing of the
# C++ library is linked (-nostdlib below).
project(imucal_example_firmware LANGUAGES C CXX)
set(CMAKE_C_STANDARD 11)

set(IMUCAL_SOURCE_DIR "" CACHE PATH
    "imucal source tree to build the runtime from (add_subdirectory); empty: find_package(imucal)")
if(IMUCAL_SOURCE_DIR)
  # The runtime only (the host side, its tests and the benchmark firmware are not configured),
  # compiled with this project's toolchain and flags.
  add_subdirectory(${IMUCAL_SOURCE_DIR} imucal EXCLUDE_FROM_ALL)
else()
  # Refuses, with a message, an install built for another CPU/ABI than this project's flags.
  find_package(imucal 0.1 CONFIG REQUIRED COMPONENTS runtime)
endif()

# The calibration blob, as `imucal export -i CAL.json --c-array imucal_example_blob` writes it.
set(EXAMPLE_BLOB_C ${CMAKE_CURRENT_SOURCE_DIR}/imucal_example_blob.c CACHE FILEPATH
    "C array of the calibration blob (imucal export --c-array imucal_example_blob)")
get_filename_component(_blob_dir ${EXAMPLE_BLOB_C} DIRECTORY)

set(_ld ${CMAKE_CURRENT_SOURCE_DIR}/mps2_an386.ld)
add_executable(imucal_example main.c board.c startup.c ${EXAMPLE_BLOB_C})
set_target_properties(imucal_example PROPERTIES SUFFIX .elf LINK_DEPENDS ${_ld})
target_include_directories(imucal_example PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${_blob_dir})
target_compile_options(imucal_example PRIVATE -Wall -Wextra -Wdouble-promotion -Werror
                       -ffunction-sections -fdata-sections)
# Link rules: our startup and linker script, no C runtime start files, no syscall stubs; from the
# toolchain only newlib-nano's libc (memcpy, memset, strncmp), libm and libgcc. A printf, malloc
# or C++ exception anywhere is then an undefined reference at link time.
target_link_options(imucal_example PRIVATE -nostdlib -T${_ld} -Wl,--gc-sections
                    -Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/imucal_example.map)
# imucal::common named before the toolchain's libraries: CMake would append it (a dependency of
# imucal::runtime) after them, and its soft-double calls would find libgcc already passed.
target_link_libraries(imucal_example PRIVATE imucal::runtime imucal::common
                      -Wl,--start-group c_nano m gcc -Wl,--end-group)
