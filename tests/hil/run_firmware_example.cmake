# cmake -DMODE=install|find_package|add_subdirectory -DSRC=<imucal source> -DWORK=<dir>
#       -DTOOLCHAIN=<toolchain file> [-DQEMU=qemu-system-arm -DPARITY=<example_parity>] -P run_firmware_example.cmake
# Tests firmware_c_example_* (cmake/ImucalExample.cmake):
#   install          cross build of the runtime alone (-DIMUCAL_BUILD_HOST=OFF, the benchmark
#                    firmware off, every host package made unfindable) + cmake --install into
#                    WORK/prefix
#   find_package     examples/firmware-c against WORK/prefix; add_subdirectory: against SRC;
#                    either is configured, built, run on QEMU mps2-an386, its output checked
#                    (load ok, sensor ok, 8 samples, 2 flagged, status 0) and compared sample by
#                    sample with the x86 runtime (PARITY)
foreach(v MODE SRC WORK TOOLCHAIN)
  if(NOT ${v})
    message(FATAL_ERROR "run_firmware_example: -D${v}= is required")
  endif()
endforeach()

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(run_out "${out}" PARENT_SCOPE)
endfunction()

set(launcher "")
find_program(CCACHE ccache)
if(CCACHE)
  set(launcher -DCMAKE_C_COMPILER_LAUNCHER=${CCACHE} -DCMAKE_CXX_COMPILER_LAUNCHER=${CCACHE})
endif()

if(MODE STREQUAL "install")
  file(REMOVE_RECURSE ${WORK}/runtime-build ${WORK}/prefix)
  # No host dependency may be looked for: each is made unfindable.
  set(no_host "")
  foreach(pkg Eigen3 Ceres nlohmann_json CLI11 Catch2)
    list(APPEND no_host -DCMAKE_DISABLE_FIND_PACKAGE_${pkg}=ON)
  endforeach()
  run("configure the runtime-only cross build"
      ${CMAKE_COMMAND} -S ${SRC} -B ${WORK}/runtime-build -DCMAKE_TOOLCHAIN_FILE=${TOOLCHAIN}
      -DCMAKE_BUILD_TYPE=Release -DIMUCAL_BUILD_HOST=OFF -DIMUCAL_BUILD_FIRMWARE_BENCH=OFF ${no_host} ${launcher})
  string(REGEX MATCH "imucal runtime ABI: [^\n]*" abi "${run_out}")
  message("${abi}")
  run("build the runtime" ${CMAKE_COMMAND} --build ${WORK}/runtime-build)
  run("install the runtime" ${CMAKE_COMMAND} --install ${WORK}/runtime-build --prefix ${WORK}/prefix)
  foreach(f include/imucal/imucal_runtime.h include/imucal/status.h include/imucal/runtime.hpp
            lib/libimucal_runtime.a lib/libimucal_common.a lib/cmake/imucal/imucalConfig.cmake
            lib/cmake/imucal/imucalConfigVersion.cmake lib/cmake/imucal/imucalTargets.cmake)
    if(NOT EXISTS ${WORK}/prefix/${f})
      message(FATAL_ERROR "cmake --install did not install ${f}")
    endif()
  endforeach()
  message("installed into ${WORK}/prefix")
  return()
endif()

foreach(v QEMU PARITY)
  if(NOT ${v})
    message(FATAL_ERROR "run_firmware_example: -D${v}= is required for MODE=${MODE}")
  endif()
endforeach()
set(bin ${WORK}/example-${MODE})
file(REMOVE_RECURSE ${bin})
if(MODE STREQUAL "find_package")
  set(how -DCMAKE_PREFIX_PATH=${WORK}/prefix)
elseif(MODE STREQUAL "add_subdirectory")
  set(how -DIMUCAL_SOURCE_DIR=${SRC})
else()
  message(FATAL_ERROR "run_firmware_example: unknown MODE=${MODE}")
endif()
run("configure examples/firmware-c (${MODE})"
    ${CMAKE_COMMAND} -S ${SRC}/examples/firmware-c -B ${bin} -DCMAKE_TOOLCHAIN_FILE=${TOOLCHAIN}
    -DCMAKE_BUILD_TYPE=Release ${how} ${launcher})
run("build examples/firmware-c (${MODE})" ${CMAKE_COMMAND} --build ${bin})
set(elf ${bin}/imucal_example.elf)
set(out ${bin}/output.txt)
execute_process(
  COMMAND ${QEMU} -M mps2-an386 -cpu cortex-m4 -nographic -monitor none -serial none
          -chardev stdio,id=semi0 -semihosting-config enable=on,target=native,chardev=semi0 -kernel ${elf}
  INPUT_FILE /dev/null OUTPUT_FILE ${out} ERROR_VARIABLE qemu_err RESULT_VARIABLE rc TIMEOUT 60)
file(READ ${out} text)
message("${text}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "firmware_c_example_${MODE}: the firmware exited with status ${rc} under QEMU ${qemu_err}")
endif()
foreach(re "load 0 ok" "sensor xsens-mti-g-710 ok" "corrected 8 flagged 2" "status 0")
  if(NOT text MATCHES "(^|\n)${re}\n")
    message(FATAL_ERROR "firmware_c_example_${MODE}: '${re}' missing from the firmware output")
  endif()
endforeach()
run("compare with the x86 runtime" ${PARITY} ${out})
message("${run_out}")
