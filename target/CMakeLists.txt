# target/: the runtime that goes on the device. Depends on common/ only.
add_library(imucal_runtime STATIC
  src/runtime.cpp
  src/runtime_c.cpp)
target_include_directories(imucal_runtime PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                 $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(imucal_runtime PUBLIC imucal_common PRIVATE $<BUILD_INTERFACE:imucal_embedded_flags>)
set_target_properties(imucal_runtime PROPERTIES EXPORT_NAME runtime)
add_library(imucal::runtime ALIAS imucal_runtime)
