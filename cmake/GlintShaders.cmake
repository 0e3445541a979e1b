# glint_add_shaders(TARGET <name> SOURCES <a.vert.glsl> ... INCLUDES <header.glsl|.h> ...)
#
# Compiles each GLSL file to SPIR-V with glslangValidator at build time and embeds it as a C++
# array, so no render ever pays for a GLSL compile. The stage comes from the file name
# (`phong.frag.glsl` -> frag). A shader that does not compile fails the build with glslang's
# "ERROR: file:line: message". The generated header <glint_spirv/NAME.h> declares
#   extern const uint32_t NAME_spv[]; extern const size_t NAME_spv_size;  (size in bytes)
# where NAME is the file name with '.' replaced by '_' and without ".glsl".
# The target is an OBJECT library: its objects are compiled into the glint archive itself
# (engine/CMakeLists.txt), so an installed glint needs no second library and exports no
# glint_shaders target.
function(glint_add_shaders)
  cmake_parse_arguments(ARG "" "TARGET" "SOURCES;INCLUDES" ${ARGN})
  set(out_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
  file(MAKE_DIRECTORY ${out_dir}/glint_spirv)
  set(debug_flag "")
  if(GLINT_SHADER_DEBUG_INFO)
    set(debug_flag "-g")
  endif()
  set(generated)
  foreach(src ${ARG_SOURCES})
    get_filename_component(file_name ${src} NAME)
    string(REGEX REPLACE "\\.glsl$" "" base ${file_name})
    string(REGEX MATCH "[a-z]+$" stage ${base})
    string(REPLACE "." "_" var ${base})
    set(spv ${out_dir}/${var}.spv)
    set(cpp ${out_dir}/${var}.spv.cpp)
    add_custom_command(
      OUTPUT ${spv}
      COMMAND glslang::glslangValidator -V --target-env vulkan1.3 ${debug_flag} -S ${stage}
              -I${CMAKE_CURRENT_SOURCE_DIR} -o ${spv} ${CMAKE_CURRENT_SOURCE_DIR}/${src}
      DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${src} ${ARG_INCLUDES}
      COMMENT "glslang ${src}"
      VERBATIM)
    add_custom_command(
      OUTPUT ${cpp}
      COMMAND ${CMAKE_COMMAND} -DSPV=${spv} -DOUT=${cpp} -DVAR=${var}
              -P ${PROJECT_SOURCE_DIR}/cmake/EmbedSpirv.cmake
      DEPENDS ${spv} ${PROJECT_SOURCE_DIR}/cmake/EmbedSpirv.cmake
      VERBATIM)
    file(WRITE ${out_dir}/glint_spirv/${var}.h.in
         "#pragma once\n#include <cstddef>\n#include <cstdint>\nextern const uint32_t ${var}_spv[];\nextern const size_t ${var}_spv_size;\n")
    configure_file(${out_dir}/glint_spirv/${var}.h.in ${out_dir}/glint_spirv/${var}.h COPYONLY)
    list(APPEND generated ${cpp})
  endforeach()
  add_library(${ARG_TARGET} OBJECT ${generated})
  target_include_directories(${ARG_TARGET} PUBLIC ${out_dir})
endfunction()
