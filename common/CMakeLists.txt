# common/: the contract host and target share (error model, blob layout, status codes).
add_library(imucal_common STATIC
  src/blob_parse.cpp
  src/blob_write.cpp
  src/m4f_panel_gemv8.cpp
  src/mat3_inverse.cpp
  src/status_names.cpp)
target_include_directories(imucal_common PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# The embedded subset's flags are this build's own, not a usage requirement of the package.
target_link_libraries(imucal_common PRIVATE $<BUILD_INTERFACE:imucal_embedded_flags>)
set_target_properties(imucal_common PROPERTIES EXPORT_NAME common)
add_library(imucal::common ALIAS imucal_common)
# Network capacities a blob may describe (common/include/imucal/capacity.hpp); empty: the header's
# defaults. The runtime's RAM follows the blob (its arena), not these.
set(IMUCAL_MAX_NN_WIDTH "" CACHE STRING "Widest dense layer / LSTM hidden size a blob may have (default 128)")
set(IMUCAL_MAX_NN_WEIGHTS "" CACHE STRING "Most network weights (floats) a blob may have (default 32768)")
set(IMUCAL_MAX_BLOB_BYTES "" CACHE STRING "Largest blob in bytes (default 262144)")
foreach(_cap IMUCAL_MAX_NN_WIDTH IMUCAL_MAX_NN_WEIGHTS IMUCAL_MAX_BLOB_BYTES)
  if(NOT "${${_cap}}" STREQUAL "")
    target_compile_definitions(imucal_common PUBLIC ${_cap}=${${_cap}})
  endif()
endforeach()
