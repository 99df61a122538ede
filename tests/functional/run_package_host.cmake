# cmake -DSRC=<imucal source> -DWORK=<dir> -DCC=<cc> -DCXX=<c++> -P run_package_host.cmake
# Test package_runtime_only_host: the runtime-only configure of a host build
# (-DIMUCAL_BUILD_HOST=OFF) with Eigen, Ceres, nlohmann_json, CLI11 and Catch2 all made
# unfindable, its build and cmake --install into WORK/prefix; then a C consumer project that does
# find_package(imucal 0.1 CONFIG REQUIRED COMPONENTS runtime), loads the demo blob
# (models/xsens-mti-g-710-default.bin, read at run time) through the C API and corrects a sample;
# and find_package with an unknown component must fail with its message.
foreach(v SRC WORK CC CXX)
  if(NOT ${v})
    message(FATAL_ERROR "run_package_host: -D${v}= is required")
  endif()
endforeach()
function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(run_out "${out}${err}" PARENT_SCOPE)
endfunction()
set(compilers -DCMAKE_C_COMPILER=${CC} -DCMAKE_CXX_COMPILER=${CXX})
find_program(CCACHE ccache)
if(CCACHE)
  list(APPEND compilers -DCMAKE_C_COMPILER_LAUNCHER=${CCACHE} -DCMAKE_CXX_COMPILER_LAUNCHER=${CCACHE})
endif()
file(REMOVE_RECURSE ${WORK})
set(no_host "")
foreach(pkg Eigen3 Ceres nlohmann_json CLI11 Catch2)
  list(APPEND no_host -DCMAKE_DISABLE_FIND_PACKAGE_${pkg}=ON)
endforeach()
run("runtime-only configure" ${CMAKE_COMMAND} -S ${SRC} -B ${WORK}/build -DCMAKE_BUILD_TYPE=Release
    -DIMUCAL_BUILD_HOST=OFF ${no_host} ${compilers})
string(REGEX MATCH "imucal runtime ABI: [^\n]*" abi "${run_out}")
message("${abi}")
run("runtime build" ${CMAKE_COMMAND} --build ${WORK}/build)
run("install" ${CMAKE_COMMAND} --install ${WORK}/build --prefix ${WORK}/prefix)

file(MAKE_DIRECTORY ${WORK}/consumer)
file(WRITE ${WORK}/consumer/CMakeLists.txt
     "cmake_minimum_required(VERSION 3.25)\nproject(consumer C CXX)\n"
     "find_package(imucal 0.1 CONFIG REQUIRED COMPONENTS \${COMPONENTS})\n"
     "add_executable(consumer main.c)\ntarget_link_libraries(consumer PRIVATE imucal::runtime)\n")
file(WRITE ${WORK}/consumer/main.c [=[
#include <stdio.h>
#include "imucal/imucal_runtime.h"
static imucal_runtime_t rt;
int main(int argc, char** argv) {
  unsigned char blob[1024];
  size_t n;
  FILE* f = argc == 2 ? fopen(argv[1], "rb") : NULL;
  float g[3] = {0.00339f, -0.00342f, 0.00338f}, a[3] = {0.058f, -0.04347f, 9.95383f}, go[3], ao[3];
  imucal_status_t st;
  unsigned flags;
  if (!f) return 2;
  n = fread(blob, 1, sizeof blob, f);
  fclose(f);
  imucal_runtime_init(&rt);
  st = imucal_load(&rt, blob, n);
  flags = imucal_correct(&rt, g, a, 25.0f, go, ao);
  printf("load %s flags %u az %.4f\n", imucal_status_name(st), flags, (double)ao[2]);
  return st == IMUCAL_OK && flags == 0u && ao[2] > 9.80f && ao[2] < 9.81f ? 0 : 1;
}
]=])
run("consumer configure" ${CMAKE_COMMAND} -S ${WORK}/consumer -B ${WORK}/consumer/build
    -DCMAKE_PREFIX_PATH=${WORK}/prefix -DCOMPONENTS=runtime ${compilers})
run("consumer build" ${CMAKE_COMMAND} --build ${WORK}/consumer/build)
run("consumer run" ${WORK}/consumer/build/consumer ${SRC}/models/xsens-mti-g-710-default.bin)
message("consumer: ${run_out}")

execute_process(COMMAND ${CMAKE_COMMAND} -S ${WORK}/consumer -B ${WORK}/consumer/build-bogus
                        -DCMAKE_PREFIX_PATH=${WORK}/prefix "-DCOMPONENTS=runtime;bogus" ${compilers}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(REGEX REPLACE "[ \t\r\n]+" " " text "${out}${err}")
if(rc EQUAL 0 OR NOT text MATCHES "unknown component\\(s\\) bogus")
  message(FATAL_ERROR "find_package(imucal COMPONENTS runtime bogus) must fail naming the component:\n${out}${err}")
endif()
message("unknown component: refused as expected")
