# Every dependency is a Debian 12 package found with find_package; nothing is downloaded.
# scripts/setup installs them (see README).
find_package(Vulkan 1.3 REQUIRED)
find_package(glslang REQUIRED)          # glslangValidator compiles shaders at build time
find_package(glm REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PNG REQUIRED)
find_package(OpenEXR 3 REQUIRED)      # libopenexr-dev: EXR output and input (io/exr_io)
find_package(TinyGLTF REQUIRED)         # shared library on Debian
find_package(tinyobjloader REQUIRED)
find_package(Threads REQUIRED)
if(GLINT_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(GLINT_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()
