// Every test process runs with VK_LAYER_KHRONOS_validation (ctest sets GLINT_VALIDATION=1), and
// any validation message that a test did not provoke on purpose fails the run. ctest runs each
// test in its own process, so this is a per-test check.
#include "vk/context.h"

#include <gtest/gtest.h>

namespace {

class ValidationEnvironment : public ::testing::Environment {
public:
    void TearDown() override {
        EXPECT_EQ(glint::vk::unexpected_validation_messages(), 0u)
            << "Vulkan validation reported messages (printed above with 'glint: validation')";
    }
};

[[maybe_unused]] auto* const g_env = ::testing::AddGlobalTestEnvironment(new ValidationEnvironment);

} // namespace
