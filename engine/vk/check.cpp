#include "vk/check.h"

#include <cstdio>
#include <cstdlib>

namespace glint::vk {

const char* result_name(VkResult result) {
    switch (result) {
#define GLINT_RESULT(name)                                                                                             \
    case name:                                                                                                         \
        return #name;
        GLINT_RESULT(VK_SUCCESS)
        GLINT_RESULT(VK_NOT_READY)
        GLINT_RESULT(VK_TIMEOUT)
        GLINT_RESULT(VK_EVENT_SET)
        GLINT_RESULT(VK_EVENT_RESET)
        GLINT_RESULT(VK_INCOMPLETE)
        GLINT_RESULT(VK_ERROR_OUT_OF_HOST_MEMORY)
        GLINT_RESULT(VK_ERROR_OUT_OF_DEVICE_MEMORY)
        GLINT_RESULT(VK_ERROR_INITIALIZATION_FAILED)
        GLINT_RESULT(VK_ERROR_DEVICE_LOST)
        GLINT_RESULT(VK_ERROR_MEMORY_MAP_FAILED)
        GLINT_RESULT(VK_ERROR_LAYER_NOT_PRESENT)
        GLINT_RESULT(VK_ERROR_EXTENSION_NOT_PRESENT)
        GLINT_RESULT(VK_ERROR_FEATURE_NOT_PRESENT)
        GLINT_RESULT(VK_ERROR_INCOMPATIBLE_DRIVER)
        GLINT_RESULT(VK_ERROR_TOO_MANY_OBJECTS)
        GLINT_RESULT(VK_ERROR_FORMAT_NOT_SUPPORTED)
        GLINT_RESULT(VK_ERROR_FRAGMENTED_POOL)
        GLINT_RESULT(VK_ERROR_UNKNOWN)
        GLINT_RESULT(VK_ERROR_OUT_OF_POOL_MEMORY)
        GLINT_RESULT(VK_PIPELINE_COMPILE_REQUIRED)
#undef GLINT_RESULT
    default:
        return "VkResult(unknown)";
    }
}

void check_failed(const char* call, const char* file, int line, VkResult result) {
    std::fprintf(stderr, "glint: internal error: %s failed with %s (%d) at %s:%d\n", call, result_name(result),
                 int(result), file, line);
    std::abort();
}

} // namespace glint::vk
