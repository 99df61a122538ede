# common/: the contract host and target share (error model, blob layout, status codes).
add_library(imucal_common STATIC
  src/blob_parse.cpp
  src/blob_write.cpp
  src/status_names.cpp)
target_include_directories(imucal_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(imucal_common PRIVATE imucal_embedded_flags)
add_library(imucal::common ALIAS imucal_common)
