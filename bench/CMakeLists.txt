# Benchmarks (Google Benchmark). Speed claims come from here, never from timed unit tests.
add_executable(glint_bench frame_bench.cpp)
target_link_libraries(glint_bench PRIVATE glint_internal benchmark::benchmark)
target_compile_definitions(glint_bench PRIVATE GLINT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
glint_warnings(glint_bench)

# The peer comparison of issue 6 (bench/compare_peer.py runs both, interleaved). glint_frames and
# glint_osmesa_peer share bench_common.h: the same command line, scene loading and frame timing.
add_executable(glint_frames glint_frames.cpp)
target_link_libraries(glint_frames PRIVATE glint_internal)
glint_warnings(glint_frames)

# The OpenGL fixed-function peer through OSMesa (Debian: libosmesa6-dev). Optional: without it
# the harness has nothing to compare against, but glint itself builds and tests as before.
# libOSMesa exports the GL entry points itself; linking libGL as well would mix two dispatchers.
find_package(PkgConfig QUIET)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(OSMESA QUIET IMPORTED_TARGET osmesa)
endif()
if(OSMESA_FOUND)
  add_executable(glint_osmesa_peer osmesa_peer.cpp)
    target_link_libraries(glint_osmesa_peer PRIVATE glint_internal PkgConfig::OSMESA)
  glint_warnings(glint_osmesa_peer)
else()
  message(STATUS "glint: OSMesa not found (pkg-config osmesa; Debian: libosmesa6-dev): skipping glint_osmesa_peer")
endif()

# glint diff's metrics on large images (no file I/O); bench/diff_vs_peer.sh times the whole CLI
# against ImageMagick.
add_executable(glint_diff_bench diff_bench.cpp)
target_link_libraries(glint_diff_bench PRIVATE glint_internal benchmark::benchmark)
glint_warnings(glint_diff_bench)

# Frame time against lights, triangles and pixels, with log-log charts (docs/benchmarks.md).
add_executable(glint_scaling scaling.cpp)
target_link_libraries(glint_scaling PRIVATE glint_internal)
glint_warnings(glint_scaling)

# What one shadow-casting light costs against the same frame without shadows, per light type
# (issue 14; docs/shadow-speed.md).
add_executable(glint_shadow_bench shadow_bench.cpp)
target_link_libraries(glint_shadow_bench PRIVATE glint_internal benchmark::benchmark)
target_compile_definitions(glint_shadow_bench PRIVATE GLINT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
glint_warnings(glint_shadow_bench)
