# common/: the contract host and target share (error model, blob layout, status codes).
add_library(imucal_common STATIC
  src/blob_parse.cpp
  src/blob_write.cpp
  src/status_names.cpp)
target_include_directories(imucal_common PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# The embedded subset's flags are this build's own, not a usage requirement of the package.
target_link_libraries(imucal_common PRIVATE $<BUILD_INTERFACE:imucal_embedded_flags>)
set_target_properties(imucal_common PROPERTIES EXPORT_NAME common)
add_library(imucal::common ALIAS imucal_common)
