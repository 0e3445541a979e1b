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
#
# Labels, so a subset can run where not everything is there (`ctest -L cpu`, `ctest -LE browser`):
#   cpu       needs neither a Vulkan device nor a browser (loaders, metrics, image files, geometry)
#   lavapipe  renders: needs a Vulkan 1.3 device (lavapipe, or the one GLINT_DEVICE names)
#   browser   opens an HTML report in headless chromium
# By test suite; every test is discovered once, under the first list that matches. scripts/test.sh
# keeps the lists honest: it runs `-L cpu` again with no Vulkan driver, so a test that needs one and
# is not listed here fails there.
set(GLINT_BROWSER_TESTS "HtmlReportBrowser.*")
set(GLINT_BROWSER_LAVAPIPE_TESTS "CheckReportBrowser.*")
set(GLINT_LAVAPIPE_SUITES AutoQualityPerObject BenchmarkCli ShadowAutoQuality ShadowSweep ShadowSweepCli CheckCli CiRecipes Cli ConcaveFace
    DeterminismEnv ErrorModel FailureModes GltfTextureGolden GltfTextureGpu GoldenHelper HdrOutputs GoldenSuite
    LectureScenes/AutoQuality LightTiles LightingGpu MixedShading ModelCli ModelLights MotionCli MotionLecture
    OutputSafety ProvenanceCli Render Orthographic RenderOutputs ResourceBudget Scenes/TiledRender ShadowAccuracy
    ShadowCli ShadowFailureModes ShadowRender ShadowTwinGpu Table/HostileCorpus TiledRenderStats ToneMapGpu
    VulkanContext)
list(TRANSFORM GLINT_LAVAPIPE_SUITES APPEND ".*")
list(JOIN GLINT_LAVAPIPE_SUITES ":" GLINT_LAVAPIPE_TESTS)
gtest_discover_tests(glint_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "${GLINT_BROWSER_TESTS}"
                     PROPERTIES LABELS browser)
gtest_discover_tests(glint_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "${GLINT_BROWSER_LAVAPIPE_TESTS}"
                     PROPERTIES LABELS "browser;lavapipe")
gtest_discover_tests(glint_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "${GLINT_LAVAPIPE_TESTS}"
                     PROPERTIES LABELS lavapipe)
gtest_discover_tests(glint_tests DISCOVERY_TIMEOUT 60
  TEST_FILTER "*-${GLINT_BROWSER_TESTS}:${GLINT_BROWSER_LAVAPIPE_TESTS}:${GLINT_LAVAPIPE_TESTS}"
  PROPERTIES LABELS cpu)
