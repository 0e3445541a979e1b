# Fuzz targets (docs/fuzzing.md). The target functions are a library in every build, so the test
# suite replays the seed corpora and every regression file through them; the libFuzzer
# executables exist only with GLINT_FUZZ=ON (clang, which also instruments the whole build:
# cmake/GlintSanitizers.cmake).
file(GLOB GLINT_FUZZ_TARGET_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/targets/*.cpp)
add_library(glint_fuzz_targets STATIC ${GLINT_FUZZ_TARGET_SOURCES} scratch.cpp
            ${PROJECT_SOURCE_DIR}/engine/cli/args.cpp)
target_include_directories(glint_fuzz_targets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glint_fuzz_targets PUBLIC glint_internal)
glint_warnings(glint_fuzz_targets)

if(GLINT_FUZZ)
  foreach(target scene_json gltf glb obj png pfm exr gallery args suite)
    add_executable(fuzz_${target} fuzz_main.cpp)
    target_compile_definitions(fuzz_${target} PRIVATE GLINT_FUZZ_TARGET=${target})
    target_link_libraries(fuzz_${target} PRIVATE glint_fuzz_targets)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    set_target_properties(fuzz_${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
  endforeach()
endif()
