#include "cli/args.h"
#include "cli/commands.h"

#include "io/provenance.h"
#include "vk/context.h"

#include <nlohmann/json.hpp>

#include <cstdio>

namespace glint::cli {

int run_info(const std::vector<std::string>& argv) {
    const std::vector<OptionSpec> specs = {
        {"--device", "", "NAME|INDEX", "mark which device `glint render --device` would pick"},
        {"--json", "", "", "print the same as one JSON object on stdout"},
    };
    auto args = parse_args(argv, specs, "glint info");
    if (!args) return report_usage(args.error());
    if (args->help) {
        std::fputs(format_help("glint info [--device NAME|INDEX] [--json]",
                               "Lists the Vulkan devices glint sees, the one it would choose and why the others "
                               "were not chosen.",
                               specs)
                       .c_str(),
                   stdout);
        return 0;
    }
    DeviceOptions options;
    options.device = args->get("--device").value_or("");
    auto devices = list_devices(options); // <glint/device.h>, the public list
    if (!devices) return report(devices.error());
    uint32_t loader = 0;
    const bool have_loader = vkEnumerateInstanceVersion(&loader) == VK_SUCCESS;
    auto version = [](uint32_t v) {
        return std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v)) + "." +
               std::to_string(VK_API_VERSION_PATCH(v));
    };
    if (args->has("--json")) {
        nlohmann::ordered_json j;
        j["glint"] = GLINT_VERSION;
        j["commit"] = git_commit();
        j["vulkan_headers"] = version(VK_HEADER_VERSION_COMPLETE);
        j["vulkan_loader"] = have_loader ? nlohmann::ordered_json(version(loader)) : nlohmann::ordered_json();
        nlohmann::ordered_json list = nlohmann::ordered_json::array();
        for (const DeviceInfo& d : *devices) {
            nlohmann::ordered_json e;
            e["index"] = d.index;
            e["name"] = d.name;
            e["chosen"] = d.chosen;
            e["type"] = d.type;
            e["api_version"] = d.api_version;
            e["driver_name"] = d.driver_name;
            e["driver_info"] = d.driver_info;
            e["vendor_id"] = d.vendor_id;
            e["device_id"] = d.device_id;
            e["driver_version"] = d.driver_version;
            e["max_image_dimension_2d"] = d.max_image_dimension_2d;
            e["max_push_constants_size"] = d.max_push_constants_size;
            e["max_storage_buffer_range"] = d.max_storage_buffer_range;
            e["max_uniform_buffer_range"] = d.max_uniform_buffer_range;
            nlohmann::ordered_json samples = nlohmann::ordered_json::array();
            for (uint32_t n : {1u, 2u, 4u, 8u, 16u, 32u, 64u})
                if (d.max_color_samples & n) samples.push_back(n);
            e["color_samples"] = samples;
            e["rejected"] = d.rejected.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(d.rejected);
            list.push_back(e);
        }
        j["devices"] = list;
        std::printf("%s\n", j.dump(2).c_str());
        return 0;
    }
    std::printf("glint %s, Vulkan headers %u.%u.%u\n", GLINT_VERSION, VK_API_VERSION_MAJOR(VK_HEADER_VERSION_COMPLETE),
                VK_API_VERSION_MINOR(VK_HEADER_VERSION_COMPLETE), VK_API_VERSION_PATCH(VK_HEADER_VERSION_COMPLETE));
    if (have_loader)
        std::printf("Vulkan loader %u.%u.%u\n", VK_API_VERSION_MAJOR(loader), VK_API_VERSION_MINOR(loader),
                    VK_API_VERSION_PATCH(loader));
    for (const DeviceInfo& d : *devices) {
        std::printf("\n[%u] %s%s\n", d.index, d.name.c_str(), d.chosen ? "  (chosen)" : "");
        std::printf("    type %s, Vulkan %s, driver %s: %s\n", d.type.c_str(), d.api_version.c_str(),
                    d.driver_name.c_str(), d.driver_info.c_str());
        std::printf("    vendor 0x%04x device 0x%04x driver version 0x%08x\n", d.vendor_id, d.device_id,
                    d.driver_version);
        std::printf("    max image %u, push constants %u bytes, storage buffer range %u, colour samples:%s%s\n",
                    d.max_image_dimension_2d, d.max_push_constants_size, d.max_storage_buffer_range,
                    (d.max_color_samples & VK_SAMPLE_COUNT_1_BIT) ? " 1" : "",
                    (d.max_color_samples & VK_SAMPLE_COUNT_4_BIT) ? " 4" : "");
        if (!d.chosen) std::printf("    not chosen: %s\n", d.rejected.empty() ? "-" : d.rejected.c_str());
    }
    return 0;
}

} // namespace glint::cli
