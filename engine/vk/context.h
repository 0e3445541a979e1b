// The Vulkan context: instance, validation messenger, the chosen device and its one queue.
// One per process, reused across frames and scenes.
#pragma once

#include <glint/device.h>
#include <glint/result.h>

#include <vulkan/vulkan.h>

#include <atomic>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

namespace glint::vk {

struct Context {
    VkInstance instance = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
    VkPhysicalDevice physical = VK_NULL_HANDLE;
    VkDevice device = VK_NULL_HANDLE;
    VkQueue queue = VK_NULL_HANDLE;
    uint32_t queue_family = 0;
    VkCommandPool command_pool = VK_NULL_HANDLE;
    VkPhysicalDeviceProperties properties{};
    VkPhysicalDeviceMemoryProperties memory{};
    DeviceInfo info;
    std::vector<DeviceInfo> all_devices;
    bool validation = false;
    // Where create_context's time went (ms): vkCreateInstance (the loader reads manifests and loads
    // the driver), vkEnumeratePhysicalDevices + properties (lavapipe creates its llvmpipe screen,
    // LLVM included), vkCreateDevice (queues, worker threads).
    double instance_ms = 0, enumerate_ms = 0, device_ms = 0;
    // Validation messages of warning or error severity seen so far (each also printed to stderr).
    std::atomic<uint32_t> validation_messages{0};

    Context() = default;
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;
    ~Context();
};

Result<std::unique_ptr<Context>> create_context(const DeviceOptions& options);

// Validation messages seen by every context of this process, minus those a test declared it
// provoked on purpose with acknowledge_validation_messages(). The test suite fails on any.
uint32_t unexpected_validation_messages();
void acknowledge_validation_messages(uint32_t count);

// Lists every device with the reason it would be rejected (for `glint info`).
Result<std::vector<DeviceInfo>> list_devices(const DeviceOptions& options);

// Runs `record` in a one-time command buffer and waits for it.
template <class F>
void submit_and_wait(Context& ctx, F&& record);
void submit_and_wait_impl(Context& ctx, void (*record)(VkCommandBuffer, void*), void* user);

template <class F>
void submit_and_wait(Context& ctx, F&& record) {
    using Fn = std::remove_reference_t<F>;
    submit_and_wait_impl(
        ctx, [](VkCommandBuffer cmd, void* user) { (*static_cast<Fn*>(user))(cmd); },
        const_cast<void*>(static_cast<const void*>(&record)));
}

} // namespace glint::vk
