#include "accuracy/stability_metrics.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace glint {

namespace {

float luminance(const float* p) { return 0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2]; }

// Peak, median and minimum of Y over the domain, and the highlight centroid (see the header).
struct Features {
    double peak = 0, median = 0, minimum = 0;
    double x = kNoValue, y = kNoValue;
    bool highlight = false;
};

Features features(const std::vector<float>& Y, const std::vector<uint8_t>& domain, int width) {
    Features f;
    std::vector<float> values;
    for (size_t i = 0; i < Y.size(); ++i)
        if (domain[i]) values.push_back(Y[i]);
    if (values.empty()) return f;
    auto mid = values.begin() + values.size() / 2;
    std::nth_element(values.begin(), mid, values.end());
    f.median = *mid;
    f.peak = *std::max_element(values.begin(), values.end());
    f.minimum = *std::min_element(values.begin(), values.end());
    f.highlight = f.peak - f.median >= 2.0 / 255.0;
    if (!f.highlight) return f;
    double level = 0.5 * (f.peak + f.median), sw = 0, sx = 0, sy = 0;
    for (size_t i = 0; i < Y.size(); ++i) {
        if (!domain[i] || Y[i] <= level) continue;
        double w = Y[i] - level;
        sw += w;
        sx += w * (double(i % size_t(width)) + 0.5);
        sy += w * (double(i / size_t(width)) + 0.5);
    }
    f.x = sx / sw, f.y = sy / sw;
    return f;
}

double rms(const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x * x;
    return v.empty() ? 0.0 : std::sqrt(s / double(v.size()));
}

double max_abs(const std::vector<double>& v) {
    double m = 0;
    for (double x : v) m = std::max(m, std::abs(x));
    return m;
}

} // namespace

TruthFrame make_truth_frame(const GroundTruth& truth) {
    TruthFrame t;
    t.width = truth.image.width, t.height = truth.image.height;
    size_t n = size_t(t.width) * size_t(t.height);
    std::vector<uint8_t> silhouette = silhouette_mask(truth.object, t.width, t.height);
    t.luminance.resize(n);
    t.interior.resize(n);
    for (size_t i = 0; i < n; ++i) {
        t.luminance[i] = luminance(&truth.image.rgba[i * 4]);
        t.interior[i] = truth.object[i] != UINT32_MAX && !silhouette[i];
    }
    return t;
}

const StabilityFrame& StabilityMeter::add(const ImageF& method, const TruthFrame& truth) {
    assert(method.width == truth.width && method.height == truth.height);
    const int w = truth.width, h = truth.height;
    const size_t n = size_t(w) * size_t(h);
    std::vector<float> Y(n);
    std::vector<uint8_t> domain(n);
    const float bg[3] = {float(background_.x), float(background_.y), float(background_.z)};
    for (size_t i = 0; i < n; ++i) {
        const float* p = &method.rgba[i * 4];
        Y[i] = luminance(p);
        bool background =
            std::abs(p[0] - bg[0]) < 1e-6f && std::abs(p[1] - bg[1]) < 1e-6f && std::abs(p[2] - bg[2]) < 1e-6f;
        domain[i] = truth.interior[i] && !background;
    }
    StabilityFrame fr;
    fr.frame = int(frames_.size());
    Features fm = features(Y, domain, w), ft = features(truth.luminance, domain, w);
    fr.peak = fm.peak * 255.0, fr.truth_peak = ft.peak * 255.0;
    size_t count = 0;
    double err = 0;
    for (size_t i = 0; i < n; ++i)
        if (domain[i]) err += std::abs(double(Y[i]) - double(truth.luminance[i])), ++count;
    fr.mean_error = count ? err / double(count) * 255.0 : 0.0;
    if (fm.highlight) fr.x = fm.x, fr.y = fm.y;
    if (ft.highlight) fr.truth_x = ft.x, fr.truth_y = ft.y;
    if (fm.highlight && ft.highlight) fr.position_error = std::hypot(fm.x - ft.x, fm.y - ft.y);

    // Lit areas at the truth's threshold, and the truth's edge length.
    bool has_edge = ft.peak - ft.minimum >= 4.0 / 255.0, method_lit = false;
    std::vector<uint8_t> lit_m(n, 0), lit_t(n, 0);
    double edge_length = 0;
    if (has_edge) {
        float tau = float(0.5 * (ft.peak + ft.minimum));
        for (size_t i = 0; i < n; ++i)
            if (domain[i]) lit_m[i] = Y[i] > tau, lit_t[i] = truth.luminance[i] > tau;
        size_t mismatch = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                size_t i = size_t(y) * size_t(w) + size_t(x);
                mismatch += lit_m[i] != lit_t[i];
                method_lit = method_lit || lit_m[i];
                if (!lit_t[i]) continue;
                auto dark = [&](int xx, int yy) {
                    if (xx < 0 || yy < 0 || xx >= w || yy >= h) return false;
                    size_t j = size_t(yy) * size_t(w) + size_t(xx);
                    return domain[j] && !lit_t[j];
                };
                if (dark(x - 1, y) || dark(x + 1, y) || dark(x, y - 1) || dark(x, y + 1)) edge_length += 1;
            }
        has_edge = edge_length > 0;
        if (has_edge) fr.edge_offset = double(mismatch) / edge_length;
    }

    if (!frames_.empty()) {
        const StabilityFrame& prev = frames_.back();
        fr.flicker = (fr.peak - prev.peak) - (fr.truth_peak - prev.truth_peak);
        if (!std::isnan(prev.position_error) && !std::isnan(fr.position_error))
            fr.step_error = std::hypot((fr.x - prev.x) - (fr.truth_x - prev.truth_x),
                                       (fr.y - prev.y) - (fr.truth_y - prev.truth_y));
        double flash = 0;
        size_t swept_m = 0, swept_t = 0, pair = 0, flashing = 0;
        for (size_t i = 0; i < n; ++i) {
            if (!domain[i] || !prev_domain_[i]) continue;
            double dm = double(Y[i]) - double(prev_method_[i]),
                   dt = double(truth.luminance[i]) - double(prev_truth_[i]);
            double excess = std::abs(dm) - std::abs(dt);
            flash = std::max(flash, excess);
            ++pair;
            flashing += excess > 8.0 / 255.0;
            swept_m += lit_m[i] != prev_lit_method_[i];
            swept_t += lit_t[i] != prev_lit_truth_[i];
        }
        fr.flash = flash * 255.0;
        fr.flash_area = pair ? 100.0 * double(flashing) / double(pair) : 0.0;
        if (has_edge && prev_has_edge_ && method_lit && prev_method_lit_)
            fr.edge_crawl = (double(swept_m) - double(swept_t)) / edge_length;
    }
    prev_method_ = std::move(Y);
    prev_truth_ = truth.luminance;
    prev_domain_ = std::move(domain);
    prev_lit_method_ = std::move(lit_m);
    prev_lit_truth_ = std::move(lit_t);
    prev_has_edge_ = has_edge;
    prev_method_lit_ = method_lit;
    frames_.push_back(fr);
    return frames_.back();
}

StabilitySummary StabilityMeter::summary() const {
    StabilitySummary s;
    s.frames = int(frames_.size());
    std::vector<double> flicker, position, step, offset, crawl, flash;
    double err = 0, lo = 0, hi = 0, area = 0;
    for (const StabilityFrame& f : frames_) {
        err += f.mean_error;
        double d = f.peak - f.truth_peak;
        lo = &f == &frames_.front() ? d : std::min(lo, d);
        hi = &f == &frames_.front() ? d : std::max(hi, d);
        if (!std::isnan(f.flash_area)) area += f.flash_area;
        if (!std::isnan(f.flicker)) flicker.push_back(f.flicker);
        if (!std::isnan(f.position_error)) position.push_back(f.position_error);
        if (!std::isnan(f.step_error)) step.push_back(f.step_error);
        if (!std::isnan(f.edge_offset)) offset.push_back(f.edge_offset);
        if (!std::isnan(f.edge_crawl)) crawl.push_back(f.edge_crawl);
        if (!std::isnan(f.flash)) flash.push_back(f.flash);
    }
    s.mean_error = frames_.empty() ? 0.0 : err / double(frames_.size());
    s.flicker_rms = rms(flicker), s.flicker_max = max_abs(flicker);
    s.position_rms = rms(position), s.position_max = max_abs(position);
    s.step_rms = rms(step), s.step_max = max_abs(step);
    for (double o : offset) s.edge_offset_mean += o / double(offset.size());
    s.edge_offset_max = max_abs(offset);
    s.crawl_rms = rms(crawl), s.crawl_max = max_abs(crawl);
    s.flash_rms = rms(flash), s.flash_max = max_abs(flash);
    s.flash_area = flash.empty() ? 0.0 : area / double(flash.size());
    s.peak_swing = hi - lo;
    s.highlight_frames = int(position.size());
    s.edge_frames = int(offset.size());
    return s;
}

} // namespace glint
