// Every test process runs with VK_LAYER_KHRONOS_validation, and any validation message that a
// test did not provoke on purpose fails the run. ctest runs each test in its own process, so this
// is a per-test check. GLINT_VALIDATION=1 is set here, before any test starts, so that every
// context in this process and every `glint` process a CLI test starts enables the layer, however
// the binary is run.
#include "vk/context.h"

#include <gtest/gtest.h>

#include <cstdlib>

namespace {

class ValidationEnvironment : public ::testing::Environment {
public:
    void TearDown() override {
        EXPECT_EQ(glint::vk::unexpected_validation_messages(), 0u)
            << "Vulkan validation reported messages (printed above with 'glint: validation')";
    }
};

[[maybe_unused]] const int g_validation_on = setenv("GLINT_VALIDATION", "1", 1);
[[maybe_unused]] auto* const g_env = ::testing::AddGlobalTestEnvironment(new ValidationEnvironment);

} // namespace
