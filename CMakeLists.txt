# imucal: IMU calibration (host trainer + `imucal` command) and its allocation-free target runtime.
cmake_minimum_required(VERSION 3.25)
project(imucal VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 11)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)

include(ImucalEmbedded)   # imucal_embedded_flags: the enforced no-heap / no-exceptions subset
include(ImucalSanitize)   # -DIMUCAL_SANITIZE=ON (ASan + UBSan), -DIMUCAL_FUZZ=ON (libFuzzer, fuzz/)

add_subdirectory(common)
add_subdirectory(target)

if(CMAKE_CROSSCOMPILING)
  # Cross build (toolchains/arm-none-eabi-cortex-m4f.cmake): the runtime and the firmware only.
  add_subdirectory(target/firmware)
else()
  enable_testing()
  add_subdirectory(host)
  add_subdirectory(tests)
  add_subdirectory(bench)
  if(IMUCAL_FUZZ)
    add_subdirectory(fuzz)  # libFuzzer targets and their ctest smoke runs (docs/fuzzing.md)
  endif()
  include(ImucalFirmware)  # builds the Cortex-M4F firmware as a sub-build when the toolchain exists
endif()
