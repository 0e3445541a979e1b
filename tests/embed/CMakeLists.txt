# An external project that embeds glint the two ways the README shows (scripts/test.sh builds it
# both ways and runs it):
#   cmake -S tests/embed -B B -DGLINT_EMBED=subdirectory -DGLINT_SOURCE=<repo>   add_subdirectory
#   cmake -S tests/embed -B B -DGLINT_EMBED=package -DCMAKE_PREFIX_PATH=<prefix> find_package
# main.cpp includes only <glint/...>; reuse.frag.glsl includes the installed lighting.glsl.
cmake_minimum_required(VERSION 3.25)
project(glint_embed_test LANGUAGES CXX)

set(GLINT_EMBED "package" CACHE STRING "How to get glint: subdirectory or package")
if(GLINT_EMBED STREQUAL "subdirectory")
  # EXCLUDE_FROM_ALL: only what embed_render links (the library) is built.
  add_subdirectory(${GLINT_SOURCE} glint EXCLUDE_FROM_ALL)
  foreach(t glint_tests glint_bench glint_cli)
    if(TARGET ${t})
      message(FATAL_ERROR "glint as a subdirectory defined ${t}: tests, bench and CLI must default to off")
    endif()
  endforeach()
else()
  find_package(glint 0.1 CONFIG REQUIRED)
endif()
foreach(f lighting.glsl tone_map.glsl glint_shared.h)
  if(NOT EXISTS "${GLINT_SHADER_DIR}/${f}")
    message(FATAL_ERROR "GLINT_SHADER_DIR (${GLINT_SHADER_DIR}) lacks ${f}")
  endif()
endforeach()

set(CMAKE_CXX_STANDARD 20)
add_executable(embed_render main.cpp)
target_link_libraries(embed_render PRIVATE glint::glint)
target_compile_options(embed_render PRIVATE -Wall -Wextra -Werror)

# Another engine's shader that reuses glint's lighting model as is.
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)
add_custom_command(OUTPUT reuse.frag.spv
  COMMAND ${GLSLANG_VALIDATOR} -V --target-env vulkan1.3 -S frag -I${GLINT_SHADER_DIR}
          -o reuse.frag.spv ${CMAKE_CURRENT_SOURCE_DIR}/reuse.frag.glsl
  DEPENDS reuse.frag.glsl VERBATIM)
add_custom_target(embed_shader ALL DEPENDS reuse.frag.spv)
