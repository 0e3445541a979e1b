#include "metrics/diff_policy.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace glint {

const char* diff_code_name(DiffCode code) {
    switch (code) {
    case DiffCode::pass:
        return "PASS";
    case DiffCode::warn:
        return "WARN";
    case DiffCode::fail:
        return "FAIL";
    case DiffCode::mismatch:
        return "MISMATCH";
    case DiffCode::unreadable:
        return "UNREADABLE";
    case DiffCode::usage:
        return "USAGE";
    case DiffCode::bad_input:
        return "BAD-INPUT";
    case DiffCode::runtime:
        return "ERROR";
    case DiffCode::output:
        return "OUTPUT-ERROR";
    }
    return "?";
}

// Order: fail threshold, fail hard, warn threshold, warn hard.
std::vector<double> DiffPolicy::count_thresholds() const {
    return {fail.threshold, fail.hard, warn.threshold, warn.hard};
}

namespace {

// Returns a reason when the tier trips, "" otherwise. `over` and `over_hard` are pixel counts.
std::string check_tier(const char* name, const DiffTier& tier, uint64_t over, uint64_t over_hard, uint64_t compared) {
    std::ostringstream s;
    if (over_hard > 0) {
        s << over_hard << " pixel(s) over the --hard-" << name << " limit " << tier.hard;
        return s.str();
    }
    const uint64_t by_percent = uint64_t(std::floor(tier.percent / 100.0 * double(compared)));
    const uint64_t allowed = std::max(tier.allowed_pixels, by_percent);
    if (over > allowed) {
        const double share = compared ? 100.0 * double(over) / double(compared) : 0.0;
        s << over << " pixel(s) (" << share << "%) over the --" << name << " threshold " << tier.threshold << ", "
          << allowed << " allowed";
        return s.str();
    }
    return "";
}

} // namespace

DiffVerdict evaluate(const DiffPolicy& policy, const Metrics& m) {
    DiffVerdict v;
    const uint64_t c = m.compared_pixels;
    v.over_fail = m.over_counts.at(0);
    if (m.nonfinite_pixels > 0) {
        std::ostringstream s;
        s << m.nonfinite_pixels << " pixel(s) with a NaN or Inf that differs (first at " << m.nonfinite_x << ","
          << m.nonfinite_y << ")";
        v.code = DiffCode::fail;
        v.reason = s.str();
        return v;
    }
    if (std::string r = check_tier("fail", policy.fail, m.over_counts.at(0), m.over_counts.at(1), c); !r.empty()) {
        v.code = DiffCode::fail;
        v.reason = r;
        return v;
    }
    if (policy.warn_enabled) {
        v.over_warn = m.over_counts.at(2);
        if (std::string r = check_tier("warn", policy.warn, m.over_counts.at(2), m.over_counts.at(3), c); !r.empty()) {
            v.code = DiffCode::warn;
            v.reason = r;
            return v;
        }
    }
    if (v.over_fail > 0) {
        std::ostringstream s;
        s << v.over_fail << " pixel(s) over the --fail threshold " << policy.fail.threshold << ", within the allowance";
        v.reason = s.str();
    }
    return v;
}

} // namespace glint
