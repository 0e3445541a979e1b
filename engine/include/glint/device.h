// Device choice: which Vulkan device glint renders on, and why the others were not taken.
#pragma once

#include <glint/result.h>

#include <cstdint>
#include <string>
#include <vector>

namespace glint {

struct DeviceOptions {
    // "" picks the default: a CPU device (Mesa lavapipe) when there is one, so images are the same
    // on every machine; otherwise the first suitable device, discrete GPUs first. A number selects
    // by index in `glint info`'s list; anything else selects the first device whose name contains
    // it (case-insensitive).
    std::string device;
    // Enables VK_LAYER_KHRONOS_validation and counts its messages (tests fail on any). When false,
    // the environment variable GLINT_VALIDATION=1 still turns it on.
    bool validation = false;
    // With `device` empty: load only Mesa's lavapipe driver manifest (when it is installed and
    // neither VK_DRIVER_FILES nor VK_ICD_FILENAMES is set), since the default choice is the CPU
    // device anyway. Saves the loader from opening every installed GPU driver at start-up. It
    // sets VK_DRIVER_FILES for this process, so it is off unless asked for (the CLI asks).
    bool only_default_driver = false;
};

struct DeviceInfo {
    uint32_t index = 0;
    std::string name;
    std::string type;        // "cpu", "discrete-gpu", ...
    std::string api_version; // "1.3.230"
    std::string driver_name; // "llvmpipe"
    std::string driver_info; // "Mesa 22.3.6 (LLVM 15.0.6)"
    uint32_t vendor_id = 0, device_id = 0, driver_version = 0;
    std::string rejected; // empty when usable; else why glint cannot use it
    uint32_t max_image_dimension_2d = 0;
    uint32_t max_push_constants_size = 0;
    uint32_t max_storage_buffer_range = 0;
    uint32_t max_uniform_buffer_range = 0;
    uint64_t min_uniform_buffer_offset_alignment = 0;
    uint32_t max_color_samples = 0; // bitmask of VkSampleCountFlags for colour attachments
    bool chosen = false;
};

// Every Vulkan device the loader reports, in `glint info`'s order, each with why glint would
// reject it (DeviceInfo::rejected, empty when usable) and which one `options` would choose
// (DeviceInfo::chosen). Fails (ErrorDomain::vulkan or device) only when Vulkan itself cannot
// start or reports no device; an unusable device is an entry, not an error.
Result<std::vector<DeviceInfo>> list_devices(const DeviceOptions& options = {});

} // namespace glint
