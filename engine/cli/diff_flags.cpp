#include "cli/diff_flags.h"

#include <limits>

namespace glint::cli {

namespace {

Status parse_tier(const Args& args, const std::string& p, DiffTier& tier) {
    constexpr double big = 1e30;
    if (auto v = args.get("--" + p)) {
        auto d = parse_double(*v, "--" + p, 0.0, big);
        if (!d) return d.error();
        tier.threshold = *d;
    }
    if (auto v = args.get("--" + p + "-percent")) {
        auto d = parse_double(*v, "--" + p + "-percent", 0.0, 100.0);
        if (!d) return d.error();
        tier.percent = *d;
    }
    if (auto v = args.get("--hard-" + p)) {
        auto d = parse_double(*v, "--hard-" + p, 0.0, big);
        if (!d) return d.error();
        tier.hard = *d;
    }
    return Ok{};
}

} // namespace

const std::vector<OptionSpec>& diff_policy_specs() {
    static const std::vector<OptionSpec> specs = {
        {"--fail", "", "T", "per-channel absolute difference (0-1 scale) a pixel may have (default 1e-6; 0: exact)"},
        {"--fail-percent", "", "P", "percent of compared pixels allowed over --fail (default 0)"},
        {"--hard-fail", "", "H", "fail if any pixel exceeds H, whatever the allowances (default off)"},
        {"--allow-failures", "", "N", "number of pixels allowed over --fail (default 0; the larger allowance wins)"},
        {"--warn", "", "T", "warn tier threshold (turns the tier on; default: the --fail threshold)"},
        {"--warn-percent", "", "P", "percent of compared pixels allowed over --warn (turns the tier on; default 0)"},
        {"--hard-warn", "", "H", "warn if any pixel exceeds H (turns the tier on)"},
    };
    return specs;
}

Result<DiffPolicy> parse_diff_policy(const Args& args) {
    DiffPolicy policy;
    if (Status s = parse_tier(args, "fail", policy.fail); !s) return s.error();
    if (auto v = args.get("--allow-failures")) {
        auto n = parse_int(*v, "--allow-failures", 0, std::numeric_limits<long>::max());
        if (!n) return n.error();
        policy.fail.allowed_pixels = uint64_t(*n);
    }
    policy.warn_enabled = args.has("--warn") || args.has("--warn-percent") || args.has("--hard-warn");
    policy.warn.threshold = policy.fail.threshold;
    if (Status s = parse_tier(args, "warn", policy.warn); !s) return s.error();
    return policy;
}

} // namespace glint::cli
