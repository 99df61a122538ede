# target/: the runtime that goes on the device. Depends on common/ only.
add_library(imucal_runtime STATIC
  src/runtime.cpp
  src/runtime_c.cpp
  src/runtime_correct.cpp
  src/slot_boot.cpp src/slot_format.cpp src/slot_write.cpp src/slots_api.cpp)
target_include_directories(imucal_runtime PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                 $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(imucal_runtime PUBLIC imucal_common PRIVATE $<BUILD_INTERFACE:imucal_embedded_flags>)
set_target_properties(imucal_runtime PROPERTIES EXPORT_NAME runtime)
add_library(imucal::runtime ALIAS imucal_runtime)
# -DIMUCAL_RUNTIME_NN=OFF: a classical-only runtime (no network code; a blob with a network is
# refused with IMUCAL_ERR_UNSUPPORTED).
option(IMUCAL_RUNTIME_NN "Runtime with the network path (OFF: classical-only, smallest code)" ON)
if(NOT IMUCAL_RUNTIME_NN)
  target_compile_definitions(imucal_runtime PRIVATE IMUCAL_RUNTIME_NN=0)
endif()
