#include "compare/comparison_json.h"

namespace glint {

namespace {

nlohmann::json channel_json(const ChannelStats& c) {
    return {
        {"mean_abs", c.mean_abs}, {"max_abs", c.max_abs}, {"rmse", c.rmse}, {"psnr", c.psnr}, {"x", c.x}, {"y", c.y},
        {"expected", c.expected}, {"actual", c.actual}};
}

} // namespace

nlohmann::json tier_json(const DiffTier& t) {
    return {{"threshold", t.threshold}, {"percent", t.percent}, {"allowed_pixels", t.allowed_pixels}, {"hard", t.hard}};
}

nlohmann::json policy_json(const DiffPolicy& p) {
    return {{"fail", tier_json(p.fail)}, {"warn", p.warn_enabled ? tier_json(p.warn) : nlohmann::json(nullptr)}};
}

nlohmann::json metrics_json(const Metrics& m, const DiffVerdict& v) {
    nlohmann::json per = nlohmann::json::array();
    for (int k = 0; k < m.channels; ++k) per.push_back(channel_json(m.channel[size_t(k)]));
    return {{"width", m.width},
            {"height", m.height},
            {"channels", m.channels},
            {"compared_pixels", m.compared_pixels},
            {"mean_abs", m.overall.mean_abs},
            {"max_abs", m.overall.max_abs},
            {"rmse", m.overall.rmse},
            {"psnr", m.overall.psnr},
            {"ssim", m.ssim},
            {"over_1_255", m.over_1_255},
            {"over_8_255", m.over_8_255},
            {"nonfinite_pixels", m.nonfinite_pixels},
            {"pixels_over_fail", v.over_fail},
            {"pixels_over_warn", v.over_warn},
            {"worst",
             {{"x", m.overall.x},
              {"y", m.overall.y},
              {"channel", m.overall.channel},
              {"expected", m.worst_expected},
              {"actual", m.worst_actual}}},
            {"per_channel", per}};
}

nlohmann::json comparison_json(const Comparison& c) {
    return {{"name", c.name},
            {"expected", c.expected_path},
            {"actual", c.actual_path},
            {"verdict", diff_code_name(c.code)},
            {"exit_code", int(c.code)},
            {"reason", c.reason},
            {"seconds", c.seconds},
            {"metrics", c.metrics ? metrics_json(*c.metrics, c.verdict) : nlohmann::json(nullptr)}};
}

} // namespace glint
