# cmake -DIMUCAL=<imucal> -DCAL=<CAL.json> -DCC=<cc> -DCXX=<c++> [-DCLANG= -DCLANGXX=] -DWORK=<dir>
#       -P check_c_array_compilers.cmake
# Test export_c_array_compilers: `imucal export --c-array` output compiles, warning-free under
# -pedantic-errors, as C89, C99 (IMUCAL_BLOB_ALIGN falls back to the compiler's attribute), C11
# (_Alignas), C++11 and C++17 (alignas), with gcc/g++ and clang/clang++ when present, and the array
# is 4-byte aligned in each (checked by the compiler: __alignof__ of the array). IAR and Arm
# Compiler 5 take their own branches of the macro, which no compiler here can exercise.
foreach(v IMUCAL CAL CC CXX WORK)
  if(NOT ${v})
    message(FATAL_ERROR "check_c_array_compilers: -D${v}= is required")
  endif()
endforeach()
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
execute_process(COMMAND ${IMUCAL} export -i ${CAL} --c-array test_blob --c-dir ${WORK}
                RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "imucal export failed (${rc}): ${err}")
endif()
file(READ ${WORK}/test_blob.c src)
if(NOT src MATCHES "IMUCAL_BLOB_ALIGN const unsigned char test_blob\\[")
  message(FATAL_ERROR "test_blob.c does not define the array with IMUCAL_BLOB_ALIGN:\n${src}")
endif()
set(check [=[
#include "test_blob.c"
typedef char test_blob_aligned[(__alignof__(test_blob) >= 4) ? 1 : -1];
int main(void) { return (test_blob[0] == 0x49 && test_blob_size > 64u) ? 0 : 1; }
]=])
file(WRITE ${WORK}/check.c "${check}")
file(WRITE ${WORK}/check.cpp "${check}")

set(n 0)
foreach(combo "CC;c89;c" "CC;c99;c" "CC;c11;c" "CXX;c++11;cpp" "CXX;c++17;cpp"
              "CLANG;c99;c" "CLANG;c11;c" "CLANGXX;c++11;cpp")
  list(GET combo 0 tool)
  list(GET combo 1 std)
  list(GET combo 2 ext)
  if(NOT ${tool})
    continue()
  endif()
  set(exe ${WORK}/check_${tool}_${std})
  execute_process(COMMAND ${${tool}} -std=${std} -Wall -Wextra -pedantic-errors -Werror -I${WORK}
                          ${WORK}/check.${ext} -o ${exe}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${${tool}} -std=${std}: the exported C array does not compile:\n${out}${err}")
  endif()
  execute_process(COMMAND ${exe} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${${tool}} -std=${std}: the compiled array does not hold the blob")
  endif()
  message("${${tool}} -std=${std}: compiles, 4-byte aligned")
  math(EXPR n "${n} + 1")
endforeach()
message("${n} compiler/standard combinations")
