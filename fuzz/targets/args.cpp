// The CLI's argument parser (engine/cli/args.cpp) with glint render's kinds of options: valued
// (`--size WxH`, `--name=value`), boolean flags, short aliases, positionals; then the number
// parsers on every value. Arguments are separated by NUL bytes.
#include "../targets.h"

#include "cli/args.h"

#include <string>
#include <vector>

namespace glint::fuzz {

int args(const uint8_t* data, size_t size) {
    static const std::vector<cli::OptionSpec> specs = {
        {"--output", "-o", "OUT.png", "image"}, {"--float", "", "OUT.pfm", "float image"},
        {"--size", "", "WxH", "size"},          {"--msaa", "", "N", "samples"},
        {"--area-samples", "", "N", "samples"}, {"--shading", "", "MODE", "mode"},
        {"--two-sided", "", "", "flag"},        {"--quiet", "-q", "", "flag"},
    };
    std::vector<std::string> argv(1);
    for (size_t i = 0; i < size; ++i) {
        if (data[i] == 0)
            argv.emplace_back();
        else
            argv.back() += char(data[i]);
    }
    Result<cli::Args> parsed = cli::parse_args(argv, specs, "glint fuzz");
    if (!parsed) return 0;
    for (const auto& [name, value] : parsed->values) {
        (void)cli::parse_int(value, name, 1, 16384);
        (void)cli::parse_double(value, name, -1e6, 1e6);
    }
    (void)cli::format_help("glint fuzz", "fuzzing", specs);
    return 0;
}

} // namespace glint::fuzz
