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

add_library(glint STATIC ${GLINT_ENGINE_SOURCES})
# include/glint/ is the stable API; the rooms under engine/ (io/scene_file.h, truth/, metrics/...)
# are reachable too, for embedders who want the loaders, the ground truth or the metrics.
target_include_directories(glint
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}
  PRIVATE ${PROJECT_SOURCE_DIR}/shaders)
target_link_libraries(glint
  PUBLIC glm::glm Vulkan::Vulkan
  PRIVATE glint_shaders nlohmann_json::nlohmann_json PNG::PNG OpenEXR::OpenEXR OpenEXR::OpenEXRCore TinyGLTF::TinyGLTF
          tinyobjloader::tinyobjloader Threads::Threads)
target_compile_definitions(glint PUBLIC GLM_FORCE_RADIANS GLM_FORCE_DEPTH_ZERO_TO_ONE
                           GLINT_VERSION="${PROJECT_VERSION}")
glint_warnings(glint)
# Only provenance.cpp sees the commit, so a new commit recompiles one file.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/io/provenance.cpp PROPERTIES
                            COMPILE_DEFINITIONS GLINT_GIT_COMMIT="${GLINT_GIT_COMMIT}")

file(GLOB GLINT_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(glint_cli ${GLINT_CLI_SOURCES})
set_target_properties(glint_cli PROPERTIES OUTPUT_NAME glint RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_include_directories(glint_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glint_cli PRIVATE glint nlohmann_json::nlohmann_json)
glint_warnings(glint_cli)
