#include "vk/context.h"

#include "vk/check.h"

#include <algorithm>
#include <chrono>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <dlfcn.h>

namespace glint::vk {

namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

std::atomic<uint32_t> g_messages{0};
std::atomic<uint32_t> g_acknowledged{0};

VKAPI_ATTR VkBool32 VKAPI_CALL on_debug_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                VkDebugUtilsMessageTypeFlagsEXT,
                                                const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
    if (severity < VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT) return VK_FALSE;
    auto* ctx = static_cast<Context*>(user);
    ctx->validation_messages.fetch_add(1);
    g_messages.fetch_add(1);
    std::fprintf(stderr, "glint: validation %s: %s\n",
                 severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT ? "error" : "warning",
                 data->pMessage ? data->pMessage : "(no message)");
    return VK_FALSE;
}

bool env_flag(const char* name) {
    const char* v = std::getenv(name);
    return v && *v && std::strcmp(v, "0") != 0;
}

std::string version_string(uint32_t v) {
    return std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v)) + "." +
           std::to_string(VK_API_VERSION_PATCH(v));
}

const char* type_name(VkPhysicalDeviceType t) {
    switch (t) {
    case VK_PHYSICAL_DEVICE_TYPE_CPU:
        return "cpu";
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
        return "discrete-gpu";
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
        return "integrated-gpu";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
        return "virtual-gpu";
    default:
        return "other";
    }
}

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return s;
}

bool has_graphics_queue(VkPhysicalDevice pd, uint32_t* family) {
    uint32_t n = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(pd, &n, nullptr);
    std::vector<VkQueueFamilyProperties> families(n);
    vkGetPhysicalDeviceQueueFamilyProperties(pd, &n, families.data());
    for (uint32_t i = 0; i < n; ++i) {
        if ((families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) && (families[i].queueFlags & VK_QUEUE_COMPUTE_BIT)) {
            *family = i;
            return true;
        }
    }
    return false;
}

bool color_attachment_ok(VkPhysicalDevice pd, VkFormat f) {
    VkFormatProperties p;
    vkGetPhysicalDeviceFormatProperties(pd, f, &p);
    return (p.optimalTilingFeatures & VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT) &&
           (p.optimalTilingFeatures & VK_FORMAT_FEATURE_TRANSFER_SRC_BIT);
}

DeviceInfo describe(VkPhysicalDevice pd, uint32_t index) {
    VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
    VkPhysicalDeviceProperties2 props{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &driver};
    vkGetPhysicalDeviceProperties2(pd, &props);
    const VkPhysicalDeviceProperties& p = props.properties;
    DeviceInfo info;
    info.index = index;
    info.name = p.deviceName;
    info.type = type_name(p.deviceType);
    info.api_version = version_string(p.apiVersion);
    info.driver_name = driver.driverName;
    info.driver_info = driver.driverInfo;
    info.vendor_id = p.vendorID;
    info.device_id = p.deviceID;
    info.driver_version = p.driverVersion;
    info.max_image_dimension_2d = p.limits.maxImageDimension2D;
    info.max_push_constants_size = p.limits.maxPushConstantsSize;
    info.max_storage_buffer_range = p.limits.maxStorageBufferRange;
    info.max_uniform_buffer_range = p.limits.maxUniformBufferRange;
    info.min_uniform_buffer_offset_alignment = p.limits.minUniformBufferOffsetAlignment;
    info.max_color_samples = p.limits.framebufferColorSampleCounts;

    uint32_t family = 0;
    VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &f13};
    if (p.apiVersion >= VK_API_VERSION_1_3) vkGetPhysicalDeviceFeatures2(pd, &features);
    if (p.apiVersion < VK_API_VERSION_1_3)
        info.rejected = "supports Vulkan " + info.api_version + " only; glint needs 1.3";
    else if (!has_graphics_queue(pd, &family))
        info.rejected = "has no queue family with graphics and compute";
    else if (!f13.dynamicRendering || !f13.synchronization2)
        info.rejected = "lacks dynamicRendering or synchronization2";
    else if (!color_attachment_ok(pd, VK_FORMAT_R8G8B8A8_UNORM) ||
             !color_attachment_ok(pd, VK_FORMAT_R32G32B32A32_SFLOAT))
        info.rejected = "cannot render to R8G8B8A8_UNORM and R32G32B32A32_SFLOAT";
    else if (p.limits.maxPushConstantsSize < 128)
        info.rejected = "has fewer than 128 bytes of push constants";
    return info;
}

Result<VkInstance> make_instance(bool validation) {
    if (validation) {
        uint32_t n = 0;
        vkEnumerateInstanceLayerProperties(&n, nullptr);
        std::vector<VkLayerProperties> layers(n);
        vkEnumerateInstanceLayerProperties(&n, layers.data());
        bool found = std::any_of(layers.begin(), layers.end(), [](const VkLayerProperties& l) {
            return std::strcmp(l.layerName, kValidationLayer) == 0;
        });
        if (!found)
            return runtime_error(std::string("validation was requested but ") + kValidationLayer +
                                     " is not installed (Debian: vulkan-validationlayers)",
                                 ErrorDomain::vulkan);
    }
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "glint";
    app.pEngineName = "glint";
    app.apiVersion = VK_API_VERSION_1_3;
    const char* layers[] = {kValidationLayer};
    const char* extensions[] = {VK_EXT_DEBUG_UTILS_EXTENSION_NAME};
    VkInstanceCreateInfo ci{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    ci.pApplicationInfo = &app;
    ci.enabledLayerCount = validation ? 1 : 0;
    ci.ppEnabledLayerNames = layers;
    ci.enabledExtensionCount = validation ? 1 : 0;
    ci.ppEnabledExtensionNames = extensions;
    VkInstance instance = VK_NULL_HANDLE;
    VkResult r = vkCreateInstance(&ci, nullptr, &instance);
    if (r == VK_ERROR_INCOMPATIBLE_DRIVER)
        return runtime_error("no Vulkan 1.3 driver is installed (Debian: mesa-vulkan-drivers provides lavapipe)",
                             ErrorDomain::vulkan);
    if (r != VK_SUCCESS)
        return runtime_error(std::string("vkCreateInstance failed: ") + result_name(r), ErrorDomain::vulkan);
    return instance;
}

std::vector<VkPhysicalDevice> physical_devices(VkInstance instance) {
    uint32_t n = 0;
    vkEnumeratePhysicalDevices(instance, &n, nullptr);
    std::vector<VkPhysicalDevice> pds(n);
    vkEnumeratePhysicalDevices(instance, &n, pds.data());
    return pds;
}

// Picks a device per options; fills every DeviceInfo's `rejected` with a reason.
Result<uint32_t> choose(std::vector<DeviceInfo>& infos, const std::string& wanted) {
    if (infos.empty())
        return runtime_error("no Vulkan device found (Debian: mesa-vulkan-drivers provides lavapipe)",
                             ErrorDomain::device);
    std::string reasons;
    auto list_reasons = [&] {
        std::string s;
        for (const DeviceInfo& d : infos)
            s +=
                "\n  [" + std::to_string(d.index) + "] " + d.name + ": " + (d.rejected.empty() ? "usable" : d.rejected);
        return s;
    };
    int best = -1;
    if (!wanted.empty()) {
        bool numeric = std::all_of(wanted.begin(), wanted.end(), [](unsigned char c) { return std::isdigit(c); });
        for (DeviceInfo& d : infos) {
            bool match =
                numeric ? std::to_string(d.index) == wanted : lower(d.name).find(lower(wanted)) != std::string::npos;
            if (!match) {
                if (d.rejected.empty()) d.rejected = "not the requested device '" + wanted + "'";
                continue;
            }
            if (d.rejected.empty() && best < 0) best = int(d.index);
        }
        if (best < 0)
            return input_error("--device " + wanted + ": no usable device matches:" + list_reasons(),
                               ErrorDomain::device);
    } else {
        // CPU first (deterministic images), then discrete, integrated, virtual and other GPUs.
        int best_rank = 1 << 30;
        for (DeviceInfo& d : infos) {
            if (!d.rejected.empty()) continue;
            int rank = d.type == "cpu" ? 0 : d.type == "discrete-gpu" ? 1 : d.type == "integrated-gpu" ? 2 : 3;
            if (rank < best_rank) best_rank = rank, best = int(d.index);
        }
        if (best < 0) return runtime_error("no usable Vulkan device:" + list_reasons(), ErrorDomain::device);
        for (DeviceInfo& d : infos)
            if (d.rejected.empty() && int(d.index) != best)
                d.rejected = "usable, but " + infos[best].name + " is preferred";
    }
    infos[best].chosen = true;
    return uint32_t(best);
}

} // namespace

// Under AddressSanitizer, keep the Vulkan driver and layer mapped until exit: the loader unloads
// them at vkDestroyInstance, and LeakSanitizer then cannot name the module of their one-time
// global allocations (it prints "<unknown module>"), so they could be neither told apart from
// glint's own leaks nor suppressed by name (tests/lsan.supp). A no-op in other builds.
// gcc defines __SANITIZE_ADDRESS__; clang 14 (the fuzz build) only answers __has_feature.
#if defined(__SANITIZE_ADDRESS__)
#define GLINT_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define GLINT_ASAN 1
#endif
#endif
void pin_driver_modules_for_sanitizers() {
#if defined(GLINT_ASAN)
    for (const char* name : {"libvulkan_lvp.so", "libVkLayer_khronos_validation.so"})
        dlopen(name, RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);
#endif
}

uint32_t unexpected_validation_messages() { return g_messages.load() - g_acknowledged.load(); }
void acknowledge_validation_messages(uint32_t count) { g_acknowledged.fetch_add(count); }

Context::~Context() {
    if (device) {
        vkDeviceWaitIdle(device);
        if (command_pool) vkDestroyCommandPool(device, command_pool, nullptr);
        vkDestroyDevice(device, nullptr);
    }
    if (messenger) {
        auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance, "vkDestroyDebugUtilsMessengerEXT"));
        if (destroy) destroy(instance, messenger, nullptr);
    }
    if (instance) vkDestroyInstance(instance, nullptr);
}

Result<std::vector<DeviceInfo>> list_devices(const DeviceOptions& options) {
    auto ctx = create_context(options);
    if (ctx) return ctx.value()->all_devices;
    // Still list what exists when none is usable.
    auto instance = make_instance(false);
    if (!instance) return instance.error();
    std::vector<DeviceInfo> infos;
    uint32_t i = 0;
    for (VkPhysicalDevice pd : physical_devices(*instance)) infos.push_back(describe(pd, i++));
    vkDestroyInstance(*instance, nullptr);
    return infos;
}

// Where Debian (and most distributions) install lavapipe's manifest.
const char* lavapipe_manifest() {
    for (const char* p : {"/usr/share/vulkan/icd.d/lvp_icd.x86_64.json", "/usr/share/vulkan/icd.d/lvp_icd.aarch64.json",
                          "/usr/share/vulkan/icd.d/lvp_icd.i686.json", "/etc/vulkan/icd.d/lvp_icd.x86_64.json"})
        if (FILE* f = std::fopen(p, "r")) {
            std::fclose(f);
            return p;
        }
    return nullptr;
}

Result<std::unique_ptr<Context>> create_context(const DeviceOptions& options) {
    if (options.only_default_driver && options.device.empty() && !std::getenv("VK_DRIVER_FILES") &&
        !std::getenv("VK_ICD_FILENAMES"))
        if (const char* manifest = lavapipe_manifest()) setenv("VK_DRIVER_FILES", manifest, 0);
    auto ctx = std::make_unique<Context>();
    ctx->validation = options.validation || env_flag("GLINT_VALIDATION");
    using Clock = std::chrono::steady_clock;
    auto ms = [](Clock::time_point a, Clock::time_point b) {
        return std::chrono::duration<double, std::milli>(b - a).count();
    };
    auto t0 = Clock::now();
    auto instance = make_instance(ctx->validation);
    if (!instance) return instance.error();
    ctx->instance = *instance;
    auto t1 = Clock::now();
    ctx->instance_ms = ms(t0, t1);

    if (ctx->validation) {
        VkDebugUtilsMessengerCreateInfoEXT mi{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
        mi.messageSeverity =
            VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
        mi.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                         VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
        mi.pfnUserCallback = on_debug_message;
        mi.pUserData = ctx.get();
        auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(ctx->instance, "vkCreateDebugUtilsMessengerEXT"));
        if (!create) return runtime_error("VK_EXT_debug_utils is not available with validation", ErrorDomain::vulkan);
        VK_CHECK(create(ctx->instance, &mi, nullptr, &ctx->messenger));
    }

    std::vector<VkPhysicalDevice> pds = physical_devices(ctx->instance);
    for (uint32_t i = 0; i < pds.size(); ++i) ctx->all_devices.push_back(describe(pds[i], i));
    auto chosen = choose(ctx->all_devices, options.device);
    if (!chosen) return chosen.error();
    ctx->physical = pds[*chosen];
    ctx->info = ctx->all_devices[*chosen];
    vkGetPhysicalDeviceProperties(ctx->physical, &ctx->properties);
    vkGetPhysicalDeviceMemoryProperties(ctx->physical, &ctx->memory);
    has_graphics_queue(ctx->physical, &ctx->queue_family);
    auto t2 = Clock::now();
    ctx->enumerate_ms = ms(t1, t2);

    float priority = 1.0f;
    VkDeviceQueueCreateInfo qi{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    qi.queueFamilyIndex = ctx->queue_family;
    qi.queueCount = 1;
    qi.pQueuePriorities = &priority;
    VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    f13.dynamicRendering = VK_TRUE;
    f13.synchronization2 = VK_TRUE;
    {
        // maintenance4 when present: glslang's Vulkan 1.3 SPIR-V declares compute sizes with
        // LocalSizeId, which requires it.
        VkPhysicalDeviceVulkan13Features have{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
        VkPhysicalDeviceFeatures2 query{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &have};
        vkGetPhysicalDeviceFeatures2(ctx->physical, &query);
        f13.maintenance4 = have.maintenance4;
    }
    VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &f13};
    VkDeviceCreateInfo di{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &features};
    di.queueCreateInfoCount = 1;
    di.pQueueCreateInfos = &qi;
    VkResult r = vkCreateDevice(ctx->physical, &di, nullptr, &ctx->device);
    if (r != VK_SUCCESS)
        return runtime_error("cannot create a Vulkan device on " + ctx->info.name + ": " + result_name(r),
                             ErrorDomain::vulkan);
    vkGetDeviceQueue(ctx->device, ctx->queue_family, 0, &ctx->queue);
    ctx->device_ms = ms(t2, Clock::now());
    pin_driver_modules_for_sanitizers();

    VkCommandPoolCreateInfo pi{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    pi.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    pi.queueFamilyIndex = ctx->queue_family;
    VK_CHECK(vkCreateCommandPool(ctx->device, &pi, nullptr, &ctx->command_pool));
    return ctx;
}

void submit_and_wait_impl(Context& ctx, void (*record)(VkCommandBuffer, void*), void* user) {
    VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    ai.commandPool = ctx.command_pool;
    ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    ai.commandBufferCount = 1;
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    VK_CHECK(vkAllocateCommandBuffers(ctx.device, &ai, &cmd));
    VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VK_CHECK(vkBeginCommandBuffer(cmd, &bi));
    record(cmd, user);
    VK_CHECK(vkEndCommandBuffer(cmd));
    VkCommandBufferSubmitInfo cs{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    cs.commandBuffer = cmd;
    VkSubmitInfo2 si{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    si.commandBufferInfoCount = 1;
    si.pCommandBufferInfos = &cs;
    VkFenceCreateInfo fi{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    VkFence fence = VK_NULL_HANDLE;
    VK_CHECK(vkCreateFence(ctx.device, &fi, nullptr, &fence));
    VK_CHECK(vkQueueSubmit2(ctx.queue, 1, &si, fence));
    VK_CHECK(vkWaitForFences(ctx.device, 1, &fence, VK_TRUE, UINT64_MAX));
    vkDestroyFence(ctx.device, fence, nullptr);
    vkFreeCommandBuffers(ctx.device, ctx.command_pool, 1, &cmd);
}

} // namespace glint::vk

namespace glint {

Result<std::vector<DeviceInfo>> list_devices(const DeviceOptions& options) { return vk::list_devices(options); }

} // namespace glint
