include(GNUInstallDirs)

# The glint library: every .cpp under engine/ except the CLI. One concern per file; the folders
# are the rooms described in docs/architecture.md.
file(GLOB_RECURSE GLINT_ENGINE_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/scene/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/model/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/vk/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/render/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/truth/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/metrics/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/compare/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/suite/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/report/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/accuracy/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/image/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/platform/*.cpp)

add_library(glint STATIC ${GLINT_ENGINE_SOURCES} $<TARGET_OBJECTS:glint_shaders>)
add_library(glint::glint ALIAS glint)
target_compile_features(glint PUBLIC cxx_std_20)
# Only include/glint/ is public (installed under include/glint/). The rooms under engine/ (io/,
# render/, vk/, ...) are private to the library; glint's own programs reach them through
# glint_internal below.
target_include_directories(glint
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/shaders
          $<TARGET_PROPERTY:glint_shaders,INTERFACE_INCLUDE_DIRECTORIES>)
# glm is public (scene.h's dvec3/dmat4). Everything else is private: a static library still
# carries the shared libraries it links as $<LINK_ONLY:...> in the export (glintConfig.cmake
# finds them); the header-only nlohmann_json is needed at build time only.
target_link_libraries(glint
  PUBLIC glm::glm
  PRIVATE Vulkan::Vulkan $<BUILD_INTERFACE:nlohmann_json::nlohmann_json> PNG::PNG OpenEXR::OpenEXR
          OpenEXR::OpenEXRCore TinyGLTF::TinyGLTF
          tinyobjloader::tinyobjloader Threads::Threads)
# No definition reaches an embedder: glm's clip-space and angle settings are not used (camera.cpp
# calls glm::perspectiveRH_ZO by name), so an embedder's own glm::perspective is untouched.
target_compile_definitions(glint PRIVATE GLINT_VERSION="${PROJECT_VERSION}")
glint_warnings(glint)
# Only provenance.cpp sees the commit, so a new commit recompiles one file.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/io/provenance.cpp PROPERTIES
                            COMPILE_DEFINITIONS GLINT_GIT_COMMIT="${GLINT_GIT_COMMIT}")

# glint's own programs (CLI, tests, benchmarks, fuzz targets) see the internal rooms and the
# generated SPIR-V headers too. Not exported, not installed: embedders use glint::glint.
add_library(glint_internal INTERFACE)
target_include_directories(glint_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/shaders
                           $<TARGET_PROPERTY:glint_shaders,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(glint_internal INTERFACE glint Vulkan::Vulkan nlohmann_json::nlohmann_json)
target_compile_definitions(glint_internal INTERFACE GLINT_VERSION="${PROJECT_VERSION}")

if(NOT GLINT_BUILD_CLI)
  return()
endif()
file(GLOB GLINT_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(glint_cli ${GLINT_CLI_SOURCES})
set_target_properties(glint_cli PROPERTIES OUTPUT_NAME glint RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(glint_cli PRIVATE glint_internal)
glint_warnings(glint_cli)
