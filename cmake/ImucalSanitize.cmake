# Sanitizer and fuzzing builds (docs/fuzzing.md), both off by default (the release build and CI are
# unchanged):
#   -DIMUCAL_SANITIZE=ON  every target (common/, target/, host/, tests/, bench/) built and linked with
#                         -fsanitize=address,undefined -fno-sanitize-recover=all, gcc or clang, so any
#                         ASan/UBSan/LSan report fails the test that triggers it.
#   -DIMUCAL_FUZZ=ON      clang only; implies IMUCAL_SANITIZE and adds -fsanitize=fuzzer-no-link
#                         (coverage for libFuzzer) to every target, then builds the libFuzzer targets
#                         of fuzz/ and their bounded ctest smoke runs (label fuzz).
# The preset `sanitize` (CMakePresets.json) is clang with both on, in build/sanitize.
option(IMUCAL_SANITIZE "Build everything with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(IMUCAL_FUZZ "Build the libFuzzer targets of fuzz/ (clang; implies IMUCAL_SANITIZE)" OFF)

if(IMUCAL_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang" OR NOT CMAKE_C_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "IMUCAL_FUZZ=ON needs clang (libFuzzer): configure with "
                        "-DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ (Debian: apt-get install "
                        "clang libclang-rt-14-dev), or use the preset: cmake --preset sanitize")
  endif()
  if(CMAKE_CROSSCOMPILING)
    message(FATAL_ERROR "IMUCAL_FUZZ=ON is a host build; drop it from the cross build")
  endif()
  set(IMUCAL_SANITIZE ON CACHE BOOL "" FORCE)
endif()

if(IMUCAL_SANITIZE AND NOT CMAKE_CROSSCOMPILING)
  set(_imucal_san -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_compile_options(${_imucal_san} -g)
  add_link_options(-fsanitize=address,undefined)
  if(IMUCAL_FUZZ)
    add_compile_options(-fsanitize=fuzzer-no-link)
  endif()
  # ASan's redzones enlarge stack frames: the embedded subset's -Wframe-larger-than=512 (an error
  # there) measures the instrumented frame, not the target's, so it is not checked in this build.
  target_compile_options(imucal_embedded_flags INTERFACE -Wno-frame-larger-than)
  message(STATUS "imucal: ASan + UBSan build (IMUCAL_SANITIZE=ON, IMUCAL_FUZZ=${IMUCAL_FUZZ})")
endif()
