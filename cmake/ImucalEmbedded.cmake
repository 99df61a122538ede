# The embedded subset of common/ and target/, enforced by the compiler (DESIGN note 13):
# no exceptions, no RTTI, no implicit float->double promotion, bounded stack frames.
add_library(imucal_embedded_flags INTERFACE)
target_compile_options(imucal_embedded_flags INTERFACE
  $<$<COMPILE_LANGUAGE:CXX>:-fno-exceptions -fno-rtti -fno-threadsafe-statics>
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wdouble-promotion -Wframe-larger-than=512
  -Werror)

# Cross builds: the runtime's objects (and the firmware's) also get IMUCAL_FIRMWARE_OPT, after the
# build type's flags so that it wins over Release's -O3, one section per function/object (for the
# firmware's --gc-sections), -fno-math-errno (std::isfinite/fabs stay builtins) and -fstack-usage
# (each object's static frame sizes in a .su file). The CPU flags are the toolchain file's.
if(CMAKE_CROSSCOMPILING)
  set(IMUCAL_FIRMWARE_OPT -O2 CACHE STRING "Optimisation flag of the whole cross build (-O2, -O3, -Os)")
  target_compile_options(imucal_embedded_flags INTERFACE
    ${IMUCAL_FIRMWARE_OPT} -ffunction-sections -fdata-sections -fno-math-errno -fstack-usage
    $<$<COMPILE_LANGUAGE:CXX>:-fno-use-cxa-atexit>)
endif()
