# cmake -DIMUCAL=<imucal> -DCAL=<CAL.json> -DREF_DIR=examples/firmware-c -DOUT_DIR=<dir> -P check_example_blob.cmake
# Test firmware_c_example_blob_fresh: the example's checked-in imucal_example_blob.c/.h are exactly
# what `imucal export --c-array imucal_example_blob` writes today from the demo's calibration.
foreach(v IMUCAL CAL REF_DIR OUT_DIR)
  if(NOT ${v})
    message(FATAL_ERROR "check_example_blob: -D${v}= is required")
  endif()
endforeach()
file(REMOVE_RECURSE ${OUT_DIR})
file(MAKE_DIRECTORY ${OUT_DIR})
execute_process(COMMAND ${IMUCAL} export -i ${CAL} --c-array imucal_example_blob --c-dir ${OUT_DIR}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "imucal export failed (${rc}): ${err}")
endif()
foreach(f imucal_example_blob.c imucal_example_blob.h)
  file(READ ${OUT_DIR}/${f} fresh)
  file(READ ${REF_DIR}/${f} ref)
  if(NOT fresh STREQUAL ref)
    message(FATAL_ERROR "${REF_DIR}/${f} differs from a fresh export (${OUT_DIR}/${f}); if the change "
                        "is deliberate, regenerate: imucal export -i models/xsens-mti-g-710-default.cal.json "
                        "--c-array imucal_example_blob --c-dir examples/firmware-c")
  endif()
endforeach()
message("examples/firmware-c/imucal_example_blob.{c,h} are what imucal export writes")
