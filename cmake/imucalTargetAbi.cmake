# The target ABI of a compiler and its flags, as the compiler itself reports it (predefined macros),
# so that the runtime and the firmware that links it agree on it. Used twice:
#   - by imucal's own configure (top CMakeLists.txt): the ABI the runtime is built for, recorded in
#     the installed imucalConfig.cmake; a cross build for ARM without -mcpu/-march fails here;
#   - by imucalConfig.cmake in the consumer's configure: find_package(imucal) fails with a message
#     when the consumer's project-wide flags compile for another ABI than the installed library.
# The signature (one line) holds what makes objects link-incompatible or misbehave together:
#   arm:    instruction set (thumb/arm), architecture and profile (7 M), procedure-call standard
#           (vfp = hard-float, base = soft/softfp), minimal enum size, wchar_t size, byte order
#   others: the architecture, byte order and pointer size
# e.g. "arm isa=thumb arch=7 profile=M pcs=vfp enum=1 wchar=4 le ptr=4" for
# -mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard. GNU ld itself refuses only the
# float-ABI half of a mismatch ("X uses VFP register arguments, Y does not"); an ARM-mode
# soft-float runtime links cleanly into a soft-float Thumb firmware and faults at run time, which
# is why the configure-time check exists.
include_guard(GLOBAL)

# imucal_probe_target_abi(<out-var> [FLAGS flag...]): compiles a probe with the project-wide flags
# (CMAKE_<LANG>_FLAGS, the toolchain file's) plus FLAGS, in C if enabled, else C++.
function(imucal_probe_target_abi out)
  cmake_parse_arguments(P "" "" "FLAGS" ${ARGN})
  get_property(langs GLOBAL PROPERTY ENABLED_LANGUAGES)
  if("C" IN_LIST langs)
    set(ext c)
  elseif("CXX" IN_LIST langs)
    set(ext cpp)
  else()
    message(FATAL_ERROR "imucal: enable C or CXX before find_package(imucal) (project(... LANGUAGES C CXX))")
  endif()
  set(dir ${CMAKE_BINARY_DIR}/CMakeFiles/imucal_abi_probe)
  file(MAKE_DIRECTORY ${dir})
  configure_file(${CMAKE_CURRENT_FUNCTION_LIST_DIR}/imucal_abi_probe.c.in ${dir}/imucal_abi_probe.${ext} COPYONLY)
  # A bare-metal compiler cannot link an executable without a board's startup and linker script.
  set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
  # Generator expressions (a consumer's add_compile_options) cannot be evaluated here: dropped.
  set(flags "")
  foreach(f IN LISTS P_FLAGS)
    if(NOT f MATCHES "\\$<")
      list(APPEND flags ${f})
    endif()
  endforeach()
  try_compile(ok ${dir}/build ${dir}/imucal_abi_probe.${ext}
              COMPILE_DEFINITIONS ${flags}
              OUTPUT_VARIABLE log
              COPY_FILE ${dir}/probe.bin)
  if(NOT ok)
    message(FATAL_ERROR "imucal: cannot compile the ABI probe with this compiler and flags:\n${log}")
  endif()
  file(STRINGS ${dir}/probe.bin sig REGEX "IMUCAL_ABI\\[[^]]*\\]" LIMIT_COUNT 1)
  string(REGEX REPLACE ".*IMUCAL_ABI\\[([^]]*)\\].*" "\\1" sig "${sig}")
  if(sig STREQUAL "")
    message(FATAL_ERROR "imucal: the ABI probe ${dir}/probe.bin holds no signature")
  endif()
  set(${out} "${sig}" PARENT_SCOPE)
endfunction()

# imucal_check_build_abi(): imucal's own configure. Sets IMUCAL_TARGET_ABI (the signature the
# runtime is compiled for) and IMUCAL_TARGET_FLAGS (the project-wide flags giving it), and refuses
# a cross build for ARM whose flags name no CPU: the objects would be the compiler's default
# (arm-none-eabi-gcc: ARM-mode armv4t, soft-float), which no Cortex-M runs.
macro(imucal_check_build_abi)
  get_directory_property(_imucal_dir_opts COMPILE_OPTIONS)
  imucal_probe_target_abi(IMUCAL_TARGET_ABI FLAGS ${_imucal_dir_opts})
  string(STRIP "${CMAKE_CXX_FLAGS} ${_imucal_dir_opts}" IMUCAL_TARGET_FLAGS)
  list(JOIN IMUCAL_TARGET_FLAGS " " IMUCAL_TARGET_FLAGS)
  message(STATUS "imucal runtime ABI: ${IMUCAL_TARGET_ABI} (flags: ${IMUCAL_TARGET_FLAGS})")
  if(CMAKE_CROSSCOMPILING AND IMUCAL_TARGET_ABI MATCHES "^arm "
     AND NOT "${CMAKE_C_FLAGS} ${CMAKE_CXX_FLAGS} ${_imucal_dir_opts}" MATCHES "-m(cpu|arch)=")
    message(FATAL_ERROR
      "imucal: this ARM cross build names no CPU (no -mcpu= or -march= in CMAKE_C_FLAGS, "
      "CMAKE_CXX_FLAGS or add_compile_options), so the runtime would be built for the compiler's "
      "default (${IMUCAL_TARGET_ABI}), which fails to link against hard-float objects or faults on "
      "a Cortex-M. Set the CPU flags for the whole project in the toolchain file, as "
      "toolchains/arm-none-eabi-cortex-m4f.cmake does (CMAKE_C_FLAGS_INIT / CMAKE_CXX_FLAGS_INIT / "
      "CMAKE_EXE_LINKER_FLAGS_INIT = -mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard), "
      "or with add_compile_options() before add_subdirectory(imucal).")
  endif()
endmacro()

# imucal_check_consumer_abi(<built-abi> <built-flags> <ok-var> <message-var>): find_package's
# side. Probes the consumer's project-wide flags; on a mismatch sets <ok-var> FALSE and
# <message-var> to what differs and what to do. IMUCAL_ABI_CHECK=OFF skips it (for a project that
# sets its CPU flags per target: GNU ld still refuses a float-ABI mismatch at link time).
function(imucal_check_consumer_abi built_abi built_flags ok_var msg_var)
  set(${ok_var} TRUE PARENT_SCOPE)
  if(DEFINED IMUCAL_ABI_CHECK AND NOT IMUCAL_ABI_CHECK)
    return()
  endif()
  get_directory_property(dir_opts COMPILE_OPTIONS)
  imucal_probe_target_abi(abi FLAGS ${dir_opts})
  if(NOT abi STREQUAL built_abi)
    set(${ok_var} FALSE PARENT_SCOPE)
    string(CONCAT msg
        "this installed imucal runtime was built for the ABI\n    ${built_abi}\n  (flags: ${built_flags})\n  "
        "but this project compiles for\n    ${abi}\n  (CMAKE_C_FLAGS: '${CMAKE_C_FLAGS}'). Objects of the "
        "two would fail to link or fault at run time. Configure this project with the same CPU "
        "flags for every target (the toolchain file imucal was built with, e.g. "
        "toolchains/arm-none-eabi-cortex-m4f.cmake from imucal's source tree), or build imucal with "
        "your flags (add_subdirectory, or a cross build + cmake --install with your toolchain file). "
        "A project that sets its CPU flags per target can skip this check with -DIMUCAL_ABI_CHECK=OFF.")
    set(${msg_var} "${msg}" PARENT_SCOPE)
  endif()
endfunction()
