# Warnings for glint's own targets. GLINT_WERROR turns them into errors (CI sets it).
function(glint_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow=local
                         -Wnon-virtual-dtor -Wcast-align -Woverloaded-virtual -Wimplicit-fallthrough
                         # Vulkan structs are initialised as {sType} on purpose (the rest zeroed).
                         -Wno-missing-field-initializers
                         # GCC 12 reports std::string concatenation at -O3 as overlapping memcpy
                         # (GCC bug 105329, a false positive).
                         -Wno-restrict)
  if(GLINT_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
