# Cross toolchain: GNU Arm Embedded (arm-none-eabi-gcc), bare metal, Cortex-M4F (FPv4-SP, hard-float
# ABI), e.g. QEMU mps2-an386.
#   cmake --preset cortex-m4f     or     cmake -S . -B build/arm -DCMAKE_TOOLCHAIN_FILE=<this file>
# A firmware project that adds imucal with add_subdirectory() or find_package() uses this file (or
# its own with the same flags) for its whole build.
#
# The CPU and ABI flags are set here, for every compile and link of the project (issue #13; this
# supersedes "flags in the targets", DESIGN note 12): set per target, anything the target list
# misses (a library added with add_subdirectory, the consumer's own code) is built for the
# compiler's default, ARM-mode armv4t soft-float, which either fails to link against hard-float
# objects ("uses VFP register arguments") or links cleanly and faults on a Cortex-M. imucal's
# configure refuses an ARM cross build without -mcpu/-march, and find_package(imucal) refuses a
# consumer whose flags give another ABI than the installed library (cmake/imucalTargetAbi.cmake).
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

set(IMUCAL_ARM_TRIPLE arm-none-eabi)
find_program(CMAKE_C_COMPILER ${IMUCAL_ARM_TRIPLE}-gcc REQUIRED)
find_program(CMAKE_CXX_COMPILER ${IMUCAL_ARM_TRIPLE}-g++ REQUIRED)
find_program(CMAKE_ASM_COMPILER ${IMUCAL_ARM_TRIPLE}-gcc REQUIRED)

set(IMUCAL_CPU_FLAGS "-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard")
set(CMAKE_C_FLAGS_INIT "${IMUCAL_CPU_FLAGS}")
set(CMAKE_CXX_FLAGS_INIT "${IMUCAL_CPU_FLAGS}")
set(CMAKE_ASM_FLAGS_INIT "${IMUCAL_CPU_FLAGS}")
# The link needs them too: they select the hard-float Thumb multilib of libc, libm and libgcc.
set(CMAKE_EXE_LINKER_FLAGS_INIT "${IMUCAL_CPU_FLAGS}")

# A bare-metal compiler cannot link a test program without a board's startup code and linker
# script, so CMake's compiler checks build a static library instead.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

# Headers and libraries come from the toolchain's own sysroot (newlib); programs (cmake, python)
# from the host.
# Arm's release tarball keeps it in <prefix>/arm-none-eabi, Debian in /usr/lib/arm-none-eabi.
get_filename_component(_imucal_arm_bin ${CMAKE_C_COMPILER} DIRECTORY)
foreach(_dir ${_imucal_arm_bin}/../${IMUCAL_ARM_TRIPLE} ${_imucal_arm_bin}/../lib/${IMUCAL_ARM_TRIPLE})
  get_filename_component(_dir ${_dir} ABSOLUTE)
  if(EXISTS ${_dir}/include AND NOT CMAKE_FIND_ROOT_PATH)
    set(CMAKE_FIND_ROOT_PATH ${_dir})
  endif()
endforeach()
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
# Packages: the sysroot and the host paths (CMAKE_PREFIX_PATH as given), so that
# find_package(imucal) finds a cross build installed into any prefix; a host (x86-64) install
# found there is refused by its version file (pointer size) and by imucal's ABI check.
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)
