# tests/: Catch2 v2 suites by level: unit/, functional/ (the imucal command end to end),
# hil/ (the target runtime's x86 build fed by host-made streams, and the firmware under QEMU).
find_package(Catch2 2.13 REQUIRED)

add_library(imucal_catch_main STATIC catch_main.cpp)
target_link_libraries(imucal_catch_main PUBLIC Catch2::Catch2)

# imucal_add_test(NAME name LABEL unit|functional|hil SOURCES a.cpp ... [LIBS ...])
# One executable per test file, registered with ctest under its label.
function(imucal_add_test)
  cmake_parse_arguments(T "" "NAME;LABEL" "SOURCES;LIBS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE imucal_catch_main imucal_host ${T_LIBS})
  target_compile_definitions(${T_NAME} PRIVATE
    IMUCAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    IMUCAL_BINARY="$<TARGET_FILE:imucal>"
    IMUCAL_EXT_DATA="${IMUCAL_EXT_DATA_DIR}"
    IMUCAL_BUILD_DIR="${CMAKE_BINARY_DIR}")
  set_target_properties(${T_NAME} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  add_test(NAME ${T_NAME} COMMAND ${T_NAME} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(${T_NAME} PROPERTIES LABELS ${T_LABEL})
  add_dependencies(${T_NAME} imucal)
endfunction()

# Real recordings with peer results live beside the project, never inside it; the tests that
# read them are registered only when the folder exists, so a clone elsewhere still passes.
get_filename_component(IMUCAL_EXT_DATA_DIR ${PROJECT_SOURCE_DIR}/../shared/data/ext ABSOLUTE)
if(EXISTS ${IMUCAL_EXT_DATA_DIR})
  set(IMUCAL_HAVE_EXT_DATA ON)
else()
  set(IMUCAL_HAVE_EXT_DATA OFF)
endif()

foreach(level unit functional hil)
  file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${level}/*_test.cpp)
  foreach(src ${tests})
    get_filename_component(name ${src} NAME_WE)
    # Tests named *_ext_test.cpp need ../shared/data/ext.
    if(name MATCHES "_ext_test$" AND NOT IMUCAL_HAVE_EXT_DATA)
      continue()
    endif()
    imucal_add_test(NAME ${name} LABEL ${level} SOURCES ${src})
  endforeach()
endforeach()
