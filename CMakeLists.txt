# imucal: IMU calibration (host trainer + `imucal` command) and its allocation-free target runtime.
cmake_minimum_required(VERSION 3.25)
project(imucal VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 11)
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)

# What is built (docs/firmware.md): the runtime (common/ + target/) always. The host side (the
# `imucal` command, tests, benchmarks; Eigen, Ceres, nlohmann_json, CLI11, Catch2) only in a host
# build at top level: a cross build or a firmware project's add_subdirectory(imucal) looks for
# none of those packages.
if(CMAKE_CROSSCOMPILING OR NOT PROJECT_IS_TOP_LEVEL)
  set(_imucal_host_default OFF)
else()
  set(_imucal_host_default ON)
endif()
option(IMUCAL_BUILD_HOST "Host side: the imucal command, tests, benchmarks (needs Eigen, Ceres, nlohmann_json, CLI11, Catch2)"
       ${_imucal_host_default})
option(IMUCAL_BUILD_FIRMWARE_BENCH "Cross builds: the QEMU mps2-an386 benchmark firmware of target/firmware"
       ${PROJECT_IS_TOP_LEVEL})
option(IMUCAL_INSTALL "install() rules and the CMake package of the runtime (find_package(imucal))"
       ${PROJECT_IS_TOP_LEVEL})
if(IMUCAL_BUILD_HOST AND CMAKE_CROSSCOMPILING)
  message(FATAL_ERROR "IMUCAL_BUILD_HOST=ON in a cross build: the host side runs on the build machine; "
                      "configure it in a separate host build (cmake --preset host)")
endif()

include(GNUInstallDirs)
include(ImucalEmbedded)   # imucal_embedded_flags: the enforced no-heap / no-exceptions subset
include(ImucalSanitize)   # -DIMUCAL_SANITIZE=ON (ASan + UBSan), -DIMUCAL_FUZZ=ON (libFuzzer, fuzz/)
include(imucalTargetAbi)  # the ABI the runtime is compiled for, refused when it is the compiler's bare default
imucal_check_build_abi()

add_subdirectory(common)
add_subdirectory(target)

if(CMAKE_CROSSCOMPILING)
  # Cross build (toolchains/arm-none-eabi-cortex-m4f.cmake): the runtime and the firmware only.
  if(IMUCAL_BUILD_FIRMWARE_BENCH)
    add_subdirectory(target/firmware)
  endif()
elseif(IMUCAL_BUILD_HOST)
  enable_testing()
  add_subdirectory(host)
  add_subdirectory(tests)
  add_subdirectory(bench)
  if(IMUCAL_FUZZ)
    add_subdirectory(fuzz)  # libFuzzer targets and their ctest smoke runs (docs/fuzzing.md)
  endif()
  include(ImucalFirmware)  # builds the Cortex-M4F firmware as a sub-build when the toolchain exists
  include(ImucalExample)   # examples/firmware-c built twice (find_package, add_subdirectory) under QEMU
endif()

if(IMUCAL_INSTALL)
  include(ImucalInstall)   # headers, libraries, imucalConfig.cmake: find_package(imucal COMPONENTS runtime)
endif()
