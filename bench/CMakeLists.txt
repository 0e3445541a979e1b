# Benchmarks (Google Benchmark). Speed claims come from here, never from timed unit tests.
add_executable(glint_bench frame_bench.cpp)
target_include_directories(glint_bench PRIVATE ${PROJECT_SOURCE_DIR}/engine)
target_link_libraries(glint_bench PRIVATE glint benchmark::benchmark)
target_compile_definitions(glint_bench PRIVATE GLINT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
glint_warnings(glint_bench)
