// VK_CHECK: for Vulkan calls that must not fail. A failure is a bug (or an exhausted machine),
// not a user error: print the call, file:line and the result's name, then abort.
#pragma once

#include <vulkan/vulkan.h>

namespace glint::vk {

const char* result_name(VkResult result);
[[noreturn]] void check_failed(const char* call, const char* file, int line, VkResult result);

} // namespace glint::vk

#define VK_CHECK(call)                                                                                                 \
    do {                                                                                                               \
        VkResult vk_check_result_ = (call);                                                                            \
        if (vk_check_result_ != VK_SUCCESS) ::glint::vk::check_failed(#call, __FILE__, __LINE__, vk_check_result_);    \
    } while (0)
