# `cmake --install` puts the libraries, their headers and a CMake package in the prefix, so that
# another project can write
#     find_package(peptkit REQUIRED)
#     target_link_libraries(app PRIVATE peptkit::locate)
# (targets: peptkit::core, peptkit::locate, peptkit::forward, peptkit::fields, peptkit::plot,
# peptkit::fields_figures, peptkit::studies, peptkit::sim, peptkit::sim_figures,
# peptkit::sim_analysis; `COMPONENTS locate` looks only for what locate needs).
include(CMakePackageConfigHelpers)
set(PEPTKIT_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/peptkit)
install(EXPORT peptkitTargets NAMESPACE peptkit:: DESTINATION ${PEPTKIT_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/peptkitConfig.cmake.in
    ${PROJECT_BINARY_DIR}/peptkitConfig.cmake INSTALL_DESTINATION ${PEPTKIT_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/peptkitConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/peptkitConfig.cmake
              ${PROJECT_BINARY_DIR}/peptkitConfigVersion.cmake
        DESTINATION ${PEPTKIT_CMAKE_DIR})
