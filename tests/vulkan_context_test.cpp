// The Vulkan context: device choice by intent with reasons, and validation that really catches.
#include "vk/context.h"

#include <gtest/gtest.h>

#include <cstdlib>

namespace glint {
namespace {

TEST(VulkanContext, TestsRunWithValidationEnabled) {
    const char* v = std::getenv("GLINT_VALIDATION");
    ASSERT_NE(v, nullptr) << "validation_env.cpp sets GLINT_VALIDATION=1 for every test";
    auto ctx = vk::create_context({});
    ASSERT_TRUE(ctx.ok()) << ctx.error().message;
    EXPECT_TRUE((*ctx)->validation);
}

TEST(VulkanContext, ValidationLayerCatchesInvalidUsage) {
    DeviceOptions o;
    o.validation = true;
    auto ctx = vk::create_context(o);
    ASSERT_TRUE(ctx.ok()) << ctx.error().message;
    vk::Context& c = **ctx;
    // A zero-sized buffer violates VUID-VkBufferCreateInfo-size-00912.
    VkBufferCreateInfo bi{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    bi.size = 0;
    bi.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    VkBuffer buffer = VK_NULL_HANDLE;
    VkResult result = vkCreateBuffer(c.device, &bi, nullptr, &buffer);
    if (result == VK_SUCCESS && buffer) vkDestroyBuffer(c.device, buffer, nullptr);
    uint32_t seen = c.validation_messages.load();
    EXPECT_GE(seen, 1u) << "the validation layer did not report a zero-sized buffer";
    vk::acknowledge_validation_messages(seen); // provoked on purpose
}

TEST(VulkanContext, DefaultDeviceIsLavapipe) {
    auto ctx = vk::create_context({});
    ASSERT_TRUE(ctx.ok()) << ctx.error().message;
    EXPECT_EQ((*ctx)->info.type, "cpu");
    EXPECT_EQ((*ctx)->info.driver_name, "llvmpipe");
    EXPECT_TRUE((*ctx)->info.chosen);
}

TEST(VulkanContext, SelectsByIndexAndByName) {
    auto by_name = vk::create_context({"LLVMPIPE", false});
    ASSERT_TRUE(by_name.ok()) << by_name.error().message;
    auto by_index = vk::create_context({std::to_string((*by_name)->info.index), false});
    ASSERT_TRUE(by_index.ok()) << by_index.error().message;
    EXPECT_EQ((*by_index)->info.name, (*by_name)->info.name);
}

TEST(VulkanContext, UnknownDeviceIsAnInputErrorListingEveryDeviceWithItsReason) {
    auto ctx = vk::create_context({"no-such-gpu", false});
    ASSERT_FALSE(ctx.ok());
    EXPECT_EQ(ctx.error().kind, ErrorKind::input);
    EXPECT_NE(ctx.error().message.find("no-such-gpu"), std::string::npos);
    EXPECT_NE(ctx.error().message.find("llvmpipe"), std::string::npos) << ctx.error().message;
}

} // namespace
} // namespace glint
