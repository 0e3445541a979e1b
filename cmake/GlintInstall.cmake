# Install rules and the CMake package: after `cmake --install build --prefix P`, an external
# project finds glint with find_package(glint CONFIG) (CMAKE_PREFIX_PATH=P) and links glint::glint.
#
#   P/include/glint/*.h                      the public API (nothing else of engine/)
#   P/lib/libglint.a                         the library, the embedded SPIR-V included
#   P/lib/cmake/glint/glintConfig.cmake      + glintConfigVersion.cmake, glintTargets.cmake
#   P/share/glint/shaders/lighting.glsl      the lighting model for reuse in other engines, with
#   P/share/glint/shaders/glint_shared.h     the layouts and constants it shares with C++
#   P/share/glint/shaders/tone_map.glsl      the tone map operators (khr-pbr-neutral, aces)
#   P/bin/glint                              the CLI, when built
#
# glintConfig.cmake sets GLINT_SHADER_DIR to the shaders folder (add_subdirectory sets it too).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(GLINT_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/glint)
set(GLINT_INSTALL_SHADERDIR ${CMAKE_INSTALL_DATADIR}/glint/shaders)

# (The include folder is glint's INSTALL_INTERFACE include directory, engine/CMakeLists.txt.)
install(TARGETS glint EXPORT glintTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/engine/include/glint DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.h")
install(FILES ${PROJECT_SOURCE_DIR}/shaders/lighting.glsl ${PROJECT_SOURCE_DIR}/shaders/glint_shared.h
              ${PROJECT_SOURCE_DIR}/shaders/tone_map.glsl ${PROJECT_SOURCE_DIR}/shaders/shadow.glsl
        DESTINATION ${GLINT_INSTALL_SHADERDIR})
if(TARGET glint_cli)
  install(TARGETS glint_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

install(EXPORT glintTargets NAMESPACE glint:: DESTINATION ${GLINT_INSTALL_CMAKEDIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/glintConfig.cmake.in
  ${PROJECT_BINARY_DIR}/glintConfig.cmake
  INSTALL_DESTINATION ${GLINT_INSTALL_CMAKEDIR}
  PATH_VARS GLINT_INSTALL_SHADERDIR)
# 0.x: a minor version may change the API, so only the same major.minor is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/glintConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/glintConfig.cmake ${PROJECT_BINARY_DIR}/glintConfigVersion.cmake
        DESTINATION ${GLINT_INSTALL_CMAKEDIR})
