# GLINT_SANITIZE builds everything with ASan + UBSan (CI runs the suite in such a build too).
if(GLINT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
# GLINT_FUZZ instruments everything for libFuzzer (coverage) with ASan + UBSan; the fuzz
# executables add -fsanitize=fuzzer at link time (fuzz/CMakeLists.txt). Needs clang.
if(GLINT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "GLINT_FUZZ needs clang (e.g. -DCMAKE_CXX_COMPILER=clang++-14)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined -g)
  add_link_options(-fsanitize=address,undefined)
endif()
