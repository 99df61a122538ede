# `cmake --install` of the runtime as a CMake package (docs/firmware.md), included by the top
# CMakeLists.txt when IMUCAL_INSTALL is ON (the default at top level):
#   <prefix>/include/imucal/...           common/ and target/ headers (C API imucal_runtime.h, C++ runtime.hpp)
#   <prefix>/lib/libimucal_runtime.a      the runtime
#   <prefix>/lib/libimucal_common.a       what it shares with the host (blob parser, status names)
#   <prefix>/lib/cmake/imucal/            imucalConfig.cmake, imucalConfigVersion.cmake,
#                                         imucalTargets*.cmake, imucalTargetAbi.cmake + its probe
# A consumer: find_package(imucal 0.1 CONFIG REQUIRED COMPONENTS runtime) then
# target_link_libraries(fw PRIVATE imucal::runtime). The config refuses unknown components and a
# consumer whose project-wide flags compile for another ABI than the one recorded here.
include(CMakePackageConfigHelpers)
set(IMUCAL_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/imucal CACHE STRING
    "Where imucalConfig.cmake is installed, relative to the prefix")

install(DIRECTORY ${PROJECT_SOURCE_DIR}/common/include/ ${PROJECT_SOURCE_DIR}/target/include/
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT runtime
        FILES_MATCHING PATTERN "*.h" PATTERN "*.hpp")
install(TARGETS imucal_runtime imucal_common EXPORT imucalTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT runtime)
install(EXPORT imucalTargets NAMESPACE imucal:: DESTINATION ${IMUCAL_INSTALL_CMAKEDIR} COMPONENT runtime)

# The ABI this build compiled the runtime for (imucal_check_build_abi), recorded in the config.
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/imucalConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/imucalConfig.cmake
                              INSTALL_DESTINATION ${IMUCAL_INSTALL_CMAKEDIR})
# 0.x: a minor version may break the API, so only the same major.minor is compatible. The
# generated file also refuses a build with another pointer size (a host install for a 32-bit target).
write_basic_package_version_file(${PROJECT_BINARY_DIR}/imucalConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/imucalConfig.cmake ${PROJECT_BINARY_DIR}/imucalConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/imucalTargetAbi.cmake ${PROJECT_SOURCE_DIR}/cmake/imucal_abi_probe.c.in
        DESTINATION ${IMUCAL_INSTALL_CMAKEDIR} COMPONENT runtime)
