cmake_minimum_required(VERSION 3.25)
project(glint VERSION 0.1.0 LANGUAGES CXX)

# Directory-scoped: applies to glint's own targets only, also when glint is a subdirectory. The
# exported library states its C++20 requirement itself (target_compile_features in engine/).
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# No build type is forced: scripts/setup.sh configures Release, an embedder's choice stands.
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  message(STATUS "glint: no CMAKE_BUILD_TYPE given (unoptimised build); scripts/setup.sh uses Release")
endif()

# Tests, benchmarks, the CLI and install rules default to on only when glint is the top-level
# project; an embedder's add_subdirectory builds just the library (and needs neither GoogleTest
# nor Google Benchmark).
option(GLINT_WERROR "Treat compiler warnings as errors" OFF)
option(GLINT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GLINT_BUILD_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
option(GLINT_BUILD_BENCH "Build the benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(GLINT_BUILD_CLI "Build the glint command-line program" ${PROJECT_IS_TOP_LEVEL})
option(GLINT_INSTALL "Generate glint's install rules and CMake package" ${PROJECT_IS_TOP_LEVEL})
option(GLINT_SHADER_DEBUG_INFO "Compile shaders with debug info (-g)" OFF)
option(GLINT_FUZZ "Build the libFuzzer targets (clang; instruments everything with ASan + UBSan)" OFF)
if(GLINT_BUILD_TESTS AND NOT GLINT_BUILD_CLI)
  message(FATAL_ERROR "GLINT_BUILD_TESTS needs GLINT_BUILD_CLI (the tests run the CLI)")
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GlintWarnings)
include(GlintSanitizers)
include(GlintDependencies)
include(GlintGitCommit)
include(GlintShaders)

add_subdirectory(shaders)
add_subdirectory(engine)
if(GLINT_BUILD_TESTS OR GLINT_FUZZ)
  add_subdirectory(fuzz)
endif()
if(GLINT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GLINT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
# lighting.glsl and glint_shared.h, for engines that reuse the lighting model (an installed
# glint's glintConfig.cmake sets the same variable to its copy).
if(NOT PROJECT_IS_TOP_LEVEL)
  set(GLINT_SHADER_DIR ${PROJECT_SOURCE_DIR}/shaders PARENT_SCOPE)
endif()
if(GLINT_INSTALL)
  include(GlintInstall)
endif()
