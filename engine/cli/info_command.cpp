#include "cli/args.h"
#include "cli/commands.h"

#include "vk/context.h"

#include <cstdio>

namespace glint::cli {

int run_info(const std::vector<std::string>& argv) {
    const std::vector<OptionSpec> specs = {
        {"--device", "", "NAME|INDEX", "mark which device `glint render --device` would pick"},
    };
    auto args = parse_args(argv, specs, "glint info");
    if (!args) return report_usage(args.error());
    if (args->help) {
        std::fputs(format_help("glint info [--device NAME|INDEX]",
                               "Lists the Vulkan devices glint sees, the one it would choose and why the others "
                               "were not chosen.", specs).c_str(), stdout);
        return 0;
    }
    DeviceOptions options;
    options.device = args->get("--device").value_or("");
    auto devices = vk::list_devices(options);
    if (!devices) return report(devices.error());
    std::printf("glint %s, Vulkan headers %u.%u.%u\n", GLINT_VERSION, VK_API_VERSION_MAJOR(VK_HEADER_VERSION_COMPLETE),
                VK_API_VERSION_MINOR(VK_HEADER_VERSION_COMPLETE), VK_API_VERSION_PATCH(VK_HEADER_VERSION_COMPLETE));
    uint32_t loader = 0;
    if (vkEnumerateInstanceVersion(&loader) == VK_SUCCESS)
        std::printf("Vulkan loader %u.%u.%u\n", VK_API_VERSION_MAJOR(loader), VK_API_VERSION_MINOR(loader),
                    VK_API_VERSION_PATCH(loader));
    for (const DeviceInfo& d : *devices) {
        std::printf("\n[%u] %s%s\n", d.index, d.name.c_str(), d.chosen ? "  (chosen)" : "");
        std::printf("    type %s, Vulkan %s, driver %s: %s\n", d.type.c_str(), d.api_version.c_str(),
                    d.driver_name.c_str(), d.driver_info.c_str());
        std::printf("    vendor 0x%04x device 0x%04x driver version 0x%08x\n", d.vendor_id, d.device_id, d.driver_version);
        std::printf("    max image %u, push constants %u bytes, storage buffer range %u, colour samples:%s%s\n",
                    d.max_image_dimension_2d, d.max_push_constants_size, d.max_storage_buffer_range,
                    (d.max_color_samples & VK_SAMPLE_COUNT_1_BIT) ? " 1" : "",
                    (d.max_color_samples & VK_SAMPLE_COUNT_4_BIT) ? " 4" : "");
        if (!d.chosen) std::printf("    not chosen: %s\n", d.rejected.empty() ? "-" : d.rejected.c_str());
    }
    return 0;
}

} // namespace glint::cli
