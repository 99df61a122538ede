# cmake -DSRC=<imucal source> -DWORK=<dir with prefix/ from firmware_c_example_install>
#       -DTOOLCHAIN=<toolchain file> -P run_package_refusals.cmake
# Test firmware_c_example_refusals: what a firmware project that gets the integration wrong is told,
# and when (each case must fail, with its message):
#   unknown component     find_package(imucal COMPONENTS runtime bogus)         configure time
#   soft-float consumer   examples/firmware-c with -mfloat-abi=soft flags       configure time (imucalConfig.cmake's ABI check)
#   same, check skipped   -DIMUCAL_ABI_CHECK=OFF                                 link time (GNU ld: "uses VFP register arguments")
#   no CPU flags          add_subdirectory(imucal) with empty CMAKE_C_FLAGS     configure time (imucal's own check;
#                         (objects would be ARM-mode armv4t soft-float: they link into a soft-float firmware and fault)
foreach(v SRC WORK TOOLCHAIN)
  if(NOT ${v})
    message(FATAL_ERROR "run_package_refusals: -D${v}= is required")
  endif()
endforeach()
if(NOT EXISTS ${WORK}/prefix/lib/cmake/imucal/imucalConfig.cmake)
  message(FATAL_ERROR "run_package_refusals: no install in ${WORK}/prefix (run firmware_c_example_install first)")
endif()

# expect_failure(<name> <step: configure|build> <expected text> <command...>)
function(expect_failure name step expected)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  string(REGEX REPLACE "[ \t\r\n]+" " " text "${out}${err}")  # CMake wraps long messages
  string(FIND "${text}" "${expected}" at)
  if(rc EQUAL 0)
    message(FATAL_ERROR "${name}: the ${step} succeeded; it must fail with \"${expected}\"")
  elseif(at EQUAL -1)
    message(FATAL_ERROR "${name}: the ${step} failed, but without \"${expected}\":\n${out}\n${err}")
  endif()
  message("${name}: ${step} refused as expected (\"${expected}\")")
endfunction()

set(soft "-mcpu=cortex-m4 -mthumb -mfloat-abi=soft")
set(root ${WORK}/refusals)
file(REMOVE_RECURSE ${root})

# 1. Unknown component.
file(MAKE_DIRECTORY ${root}/component)
file(WRITE ${root}/component/CMakeLists.txt
     "cmake_minimum_required(VERSION 3.25)\nproject(consumer C CXX)\n"
     "find_package(imucal 0.1 CONFIG REQUIRED COMPONENTS runtime bogus)\n")
expect_failure("unknown component" configure "unknown component(s) bogus"
  ${CMAKE_COMMAND} -S ${root}/component -B ${root}/component/build -DCMAKE_TOOLCHAIN_FILE=${TOOLCHAIN}
  -DCMAKE_PREFIX_PATH=${WORK}/prefix)

# 2. A soft-float consumer against the hard-float install: refused by find_package.
set(soft_flags -DCMAKE_C_FLAGS=${soft} -DCMAKE_CXX_FLAGS=${soft} -DCMAKE_EXE_LINKER_FLAGS=${soft})
expect_failure("soft-float consumer" configure "pcs=base"
  ${CMAKE_COMMAND} -S ${SRC}/examples/firmware-c -B ${root}/soft -DCMAKE_TOOLCHAIN_FILE=${TOOLCHAIN}
  -DCMAKE_PREFIX_PATH=${WORK}/prefix ${soft_flags})

# 3. The same with the configure check skipped: the linker's ABI attribute check refuses it.
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SRC}/examples/firmware-c -B ${root}/soft-nocheck
                        -DCMAKE_TOOLCHAIN_FILE=${TOOLCHAIN} -DCMAKE_PREFIX_PATH=${WORK}/prefix ${soft_flags}
                        -DIMUCAL_ABI_CHECK=OFF
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "soft-float consumer, IMUCAL_ABI_CHECK=OFF: the configure failed:\n${err}")
endif()
expect_failure("soft-float consumer, check skipped" build "uses VFP register arguments"
  ${CMAKE_COMMAND} --build ${root}/soft-nocheck)

# 4. add_subdirectory with a toolchain that gives no CPU flags: refused by imucal's configure.
expect_failure("no CPU flags" configure "names no CPU"
  ${CMAKE_COMMAND} -S ${SRC}/examples/firmware-c -B ${root}/noflags -DCMAKE_TOOLCHAIN_FILE=${TOOLCHAIN}
  -DIMUCAL_SOURCE_DIR=${SRC} -DCMAKE_C_FLAGS= -DCMAKE_CXX_FLAGS= -DCMAKE_EXE_LINKER_FLAGS=)
