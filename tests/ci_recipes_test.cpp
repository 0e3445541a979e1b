// docs/ci/'s recipes (CI matrix, Kubernetes Indexed Job + Dockerfile, Slurm array), checked as far
// as this machine allows by tests/ci_recipes_check.py: their structure, and their shard and merge
// commands run as written against this build, each merged report equal to the unsharded one.
// python3-yaml and shellcheck are test dependencies (scripts/test.sh installs them); without
// them this test FAILS rather than skips.
#include "test_util.h"

#include <gtest/gtest.h>

namespace glint {
namespace {

TEST(CiRecipes, MatrixIndexedJobAndSlurmArrayRunAndMergeToTheUnshardedReport) {
    ASSERT_EQ(test::run_command("python3 -c 'import yaml' 2>&1").code, 0)
        << "python3-yaml is not installed (apt-get install python3-yaml; scripts/test.sh does it)";
    const std::string work = std::string(GLINT_BINARY_DIR) + "/test-output/ci-recipes";
    test::CliRun r =
        test::run_command("python3 " + test::source_path("tests/ci_recipes_check.py") + " --source " +
                          std::string(GLINT_SOURCE_DIR) + " --glint " + GLINT_CLI_PATH + " --work " + work + " 2>&1");
    EXPECT_EQ(r.code, 0) << r.out;
}

} // namespace
} // namespace glint
