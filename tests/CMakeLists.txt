file(GLOB GLINT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(glint_tests ${GLINT_TEST_SOURCES})
target_link_libraries(glint_tests PRIVATE glint_internal glint_fuzz_targets GTest::gtest GTest::gtest_main
                      PNG::PNG OpenEXR::OpenEXR)
target_compile_definitions(glint_tests PRIVATE
  GLINT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  GLINT_BINARY_DIR="${PROJECT_BINARY_DIR}"
  GLINT_CLI_PATH="$<TARGET_FILE:glint_cli>")
add_dependencies(glint_tests glint_cli)
glint_warnings(glint_tests)

include(GoogleTest)
# Every test runs with the Khronos validation layer: validation_env.cpp turns it on in the test
# process (and so in every CLI process a test starts) and fails a test on any message.
gtest_discover_tests(glint_tests DISCOVERY_TIMEOUT 60)
