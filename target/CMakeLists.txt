# target/: the runtime that goes on the device. Depends on common/ only.
add_library(imucal_runtime STATIC
  src/runtime.cpp
  src/runtime_c.cpp
  src/slot_boot.cpp src/slot_format.cpp src/slot_write.cpp src/slots_api.cpp)
target_include_directories(imucal_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(imucal_runtime PUBLIC imucal_common PRIVATE imucal_embedded_flags)
add_library(imucal::runtime ALIAS imucal_runtime)
