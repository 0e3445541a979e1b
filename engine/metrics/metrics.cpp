// Error metrics (see metrics.h for the contract).
//
// Speed: each row is reduced on its own (so the result is the same for any thread count), and the
// inner loops work on fixed blocks of 4 pixels x 4 channels held in lane arrays, element-wise, so
// the compiler can vectorise them without reassociating floating-point sums (it may not do that
// for a plain `sum += x` loop without -ffast-math). Rows that contain a NaN or Inf anywhere take a
// scalar path with the exact non-finite rules; they are rare, and the fast path then needs no
// per-element tests.
#include "metrics/metrics.h"

#include "truth/parallel.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <thread>

namespace glint {

namespace {

constexpr uint32_t exponent_bits = 0x7f800000u;

inline bool is_finite_bits(float v) { return (std::bit_cast<uint32_t>(v) & exponent_bits) != exponent_bits; }

// The difference of one element under the rules of metrics.h: |a - b| when both are finite, 0
// when they are bitwise equal, otherwise a mismatch (returns 0 and sets `mismatch`).
inline float element_diff(float a, float b, bool& mismatch) {
    if (is_finite_bits(a) && is_finite_bits(b)) return std::fabs(a - b);
    if (std::bit_cast<uint32_t>(a) != std::bit_cast<uint32_t>(b)) mismatch = true;
    return 0.0f;
}

struct RowStats {
    std::array<double, 4> sum_abs{};
    std::array<double, 4> sum_sq{};
    std::array<float, 4> max{};
    uint32_t compared = 0;
    uint32_t nonfinite = 0;
    int first_nonfinite_x = -1;
};

// True when any element of the row (masked or not) is NaN or Inf. Integer OR over the exponent
// test: vectorises, unlike a float comparison chain.
bool row_has_nonfinite(const float* a, const float* b, size_t n) {
    uint32_t bad = 0;
    for (size_t i = 0; i < n; ++i) {
        uint32_t ba, bb;
        std::memcpy(&ba, a + i, 4);
        std::memcpy(&bb, b + i, 4);
        bad |= uint32_t((ba & exponent_bits) == exponent_bits) | uint32_t((bb & exponent_bits) == exponent_bits);
    }
    return bad != 0;
}

// Fast path for a row with only finite values. `weight[c]` is 1 for compared channels, 0 for the
// others; `pm` receives the per-pixel error (max over compared channels, 0 if excluded).
template <bool Masked>
void row_finite(const float* a, const float* b, const uint8_t* mask, int w, const float weight[4], float* pm,
                RowStats& s) {
    double sa[16] = {}, ss[16] = {};
    float mx[16] = {};
    uint32_t compared = 0;
    int x = 0;
    for (; x + 4 <= w; x += 4) {
        const float* pa = a + size_t(x) * 4;
        const float* pb = b + size_t(x) * 4;
        float keep[4];
        for (int p = 0; p < 4; ++p) keep[p] = Masked ? float(mask[x + p] == 0) : 1.0f;
        float d[16];
        for (int k = 0; k < 16; ++k) d[k] = std::fabs(pa[k] - pb[k]) * (keep[k >> 2] * weight[k & 3]);
        for (int k = 0; k < 16; ++k) {
            sa[k] += double(d[k]);
            ss[k] += double(d[k]) * double(d[k]);
            mx[k] = mx[k] < d[k] ? d[k] : mx[k];
        }
        for (int p = 0; p < 4; ++p)
            pm[x + p] = std::max(std::max(d[4 * p], d[4 * p + 1]), std::max(d[4 * p + 2], d[4 * p + 3]));
        for (int p = 0; p < 4; ++p) compared += uint32_t(keep[p]);
    }
    for (; x < w; ++x) { // the last 0-3 pixels, into lanes 0-3
        const float keep = Masked ? float(mask[x] == 0) : 1.0f;
        float d[4];
        for (int c = 0; c < 4; ++c) d[c] = std::fabs(a[size_t(x) * 4 + c] - b[size_t(x) * 4 + c]) * (keep * weight[c]);
        for (int c = 0; c < 4; ++c) {
            sa[c] += double(d[c]);
            ss[c] += double(d[c]) * double(d[c]);
            mx[c] = mx[c] < d[c] ? d[c] : mx[c];
        }
        pm[x] = std::max(std::max(d[0], d[1]), std::max(d[2], d[3]));
        compared += uint32_t(keep);
    }
    for (int c = 0; c < 4; ++c) { // lanes c, c+4, c+8, c+12 hold channel c; fixed order
        s.sum_abs[c] = (sa[c] + sa[c + 4]) + (sa[c + 8] + sa[c + 12]);
        s.sum_sq[c] = (ss[c] + ss[c + 4]) + (ss[c + 8] + ss[c + 12]);
        s.max[c] = std::max(std::max(mx[c], mx[c + 4]), std::max(mx[c + 8], mx[c + 12]));
    }
    s.compared = compared;
}

// Exact path for a row that holds a NaN or Inf somewhere.
void row_nonfinite(const float* a, const float* b, const uint8_t* mask, int w, int channels, float* pm, RowStats& s) {
    for (int x = 0; x < w; ++x) {
        pm[x] = 0.0f;
        if (mask && mask[x]) continue;
        ++s.compared;
        bool mismatch = false;
        float worst = 0.0f;
        for (int c = 0; c < channels; ++c) {
            const float d = element_diff(a[size_t(x) * 4 + c], b[size_t(x) * 4 + c], mismatch);
            s.sum_abs[c] += double(d);
            s.sum_sq[c] += double(d) * double(d);
            s.max[c] = std::max(s.max[c], d);
            worst = std::max(worst, d);
        }
        pm[x] = worst;
        if (mismatch) {
            pm[x] = std::numeric_limits<float>::infinity();
            if (s.nonfinite++ == 0) s.first_nonfinite_x = x;
        }
    }
}

int resolve_threads(int threads) {
    return threads > 0 ? threads : int(std::max(1u, std::thread::hardware_concurrency()));
}

} // namespace

Metrics compute_metrics(const ImageF& expected, const ImageF& actual, const MetricOptions& options) {
    const int w = expected.width, h = expected.height;
    const int channels = std::clamp(options.channels, 1, 4);
    const uint8_t* mask = options.mask ? options.mask->data() : nullptr;
    Metrics m;
    m.width = w;
    m.height = h;
    m.channels = channels;

    // Thresholds counted per pixel: the two fixed ones, then the caller's.
    std::vector<float> thresholds = {float(1.0 / 255.0 * (1.0 + threshold_slack)),
                                     float(8.0 / 255.0 * (1.0 + threshold_slack))};
    for (double t : options.count_thresholds)
        thresholds.push_back(std::isinf(t) ? std::numeric_limits<float>::infinity()
                                           : float(t * (1.0 + threshold_slack)));
    const size_t nt = thresholds.size();

    std::vector<RowStats> rows(size_t(std::max(h, 0)));
    std::vector<uint32_t> counts(rows.size() * nt, 0);
    const float weight[4] = {1.0f, channels > 1 ? 1.0f : 0.0f, channels > 2 ? 1.0f : 0.0f, channels > 3 ? 1.0f : 0.0f};
    const int threads = resolve_threads(options.threads);

    parallel_rows(h, threads, [&](int y) {
        thread_local std::vector<float> pm;
        pm.resize(size_t(w));
        const float* a = expected.rgba.data() + size_t(y) * size_t(w) * 4;
        const float* b = actual.rgba.data() + size_t(y) * size_t(w) * 4;
        const uint8_t* mrow = mask ? mask + size_t(y) * size_t(w) : nullptr;
        RowStats& s = rows[size_t(y)];
        if (row_has_nonfinite(a, b, size_t(w) * 4))
            row_nonfinite(a, b, mrow, w, channels, pm.data(), s);
        else if (mrow)
            row_finite<true>(a, b, mrow, w, weight, pm.data(), s);
        else
            row_finite<false>(a, b, nullptr, w, weight, pm.data(), s);
        // A pixel counts once: its max over channels is compared. A mismatch (+inf) exceeds every
        // finite threshold; an infinite one (a tier that is off) is never exceeded.
        for (size_t k = 0; k < nt; ++k) {
            const float t = thresholds[k];
            uint32_t c = 0;
            for (int x = 0; x < w; ++x) c += uint32_t(pm[size_t(x)] > t);
            counts[size_t(y) * nt + k] = c;
        }
    });

    // Reduce the rows in order.
    std::array<double, 4> sum_abs{}, sum_sq{};
    std::array<float, 4> max{};
    std::vector<uint64_t> total(nt, 0);
    for (int y = 0; y < h; ++y) {
        const RowStats& s = rows[size_t(y)];
        m.compared_pixels += s.compared;
        for (int c = 0; c < channels; ++c) {
            sum_abs[size_t(c)] += s.sum_abs[size_t(c)];
            sum_sq[size_t(c)] += s.sum_sq[size_t(c)];
            max[size_t(c)] = std::max(max[size_t(c)], s.max[size_t(c)]);
        }
        if (s.nonfinite && m.nonfinite_pixels == 0) {
            m.nonfinite_x = s.first_nonfinite_x;
            m.nonfinite_y = y;
        }
        m.nonfinite_pixels += s.nonfinite;
        for (size_t k = 0; k < nt; ++k) total[k] += counts[size_t(y) * nt + k];
    }
    const double n = double(m.compared_pixels);
    m.over_1_255 = n > 0 ? double(total[0]) / n : 0.0;
    m.over_8_255 = n > 0 ? double(total[1]) / n : 0.0;
    m.over_counts.assign(total.begin() + 2, total.end());

    auto psnr = [](double mse) {
        return mse > 0.0 ? 10.0 * std::log10(1.0 / mse) : std::numeric_limits<double>::infinity();
    };
    // Finds the first compared pixel in scan order whose channel-c difference equals max[c]: the
    // first row whose row max equals it, rescanned with the same float operations.
    auto locate = [&](int c, ChannelStats& cs) {
        for (int y = 0; y < h; ++y) {
            if (rows[size_t(y)].compared == 0 || rows[size_t(y)].max[size_t(c)] != max[size_t(c)]) continue;
            const float* a = expected.rgba.data() + size_t(y) * size_t(w) * 4;
            const float* b = actual.rgba.data() + size_t(y) * size_t(w) * 4;
            for (int x = 0; x < w; ++x) {
                if (mask && mask[size_t(y) * size_t(w) + size_t(x)]) continue;
                bool mismatch = false;
                const float d = element_diff(a[size_t(x) * 4 + size_t(c)], b[size_t(x) * 4 + size_t(c)], mismatch);
                if (d == max[size_t(c)]) {
                    cs.x = x;
                    cs.y = y;
                    cs.channel = c;
                    cs.expected = a[size_t(x) * 4 + size_t(c)];
                    cs.actual = b[size_t(x) * 4 + size_t(c)];
                    return;
                }
            }
        }
    };

    double all_abs = 0.0, all_sq = 0.0;
    for (int c = 0; c < channels; ++c) {
        ChannelStats& cs = m.channel[size_t(c)];
        const double mse = n > 0 ? sum_sq[size_t(c)] / n : 0.0;
        cs.mean_abs = n > 0 ? sum_abs[size_t(c)] / n : 0.0;
        cs.max_abs = double(max[size_t(c)]);
        cs.rmse = std::sqrt(mse);
        cs.psnr = psnr(mse);
        if (n > 0) locate(c, cs);
        all_abs += sum_abs[size_t(c)];
        all_sq += sum_sq[size_t(c)];
    }
    const double ne = n * channels;
    m.overall.mean_abs = ne > 0 ? all_abs / ne : 0.0;
    m.overall.rmse = ne > 0 ? std::sqrt(all_sq / ne) : 0.0;
    m.overall.psnr = psnr(ne > 0 ? all_sq / ne : 0.0);
    // Overall worst: the largest channel max; among equals the first in scan order, then channel.
    for (int c = 0; c < channels; ++c) {
        const ChannelStats& cs = m.channel[size_t(c)];
        if (cs.x < 0) continue;
        const ChannelStats& o = m.overall;
        const bool better = o.x < 0 || cs.max_abs > o.max_abs ||
                            (cs.max_abs == o.max_abs && (cs.y < o.y || (cs.y == o.y && cs.x < o.x)));
        if (better) {
            const double mean = m.overall.mean_abs, rmse = m.overall.rmse, p = m.overall.psnr;
            m.overall = cs;
            m.overall.mean_abs = mean;
            m.overall.rmse = rmse;
            m.overall.psnr = p;
        }
    }
    if (m.overall.x >= 0) {
        const float* a = expected.at(m.overall.x, m.overall.y);
        const float* b = actual.at(m.overall.x, m.overall.y);
        for (int c = 0; c < 4; ++c) {
            m.worst_expected[size_t(c)] = a[c];
            m.worst_actual[size_t(c)] = b[c];
        }
    }
    if (options.ssim) m.ssim = compute_ssim(expected, actual, options.mask, threads);
    return m;
}

// ---- SSIM ------------------------------------------------------------------------------------
//
// Separable Gaussian filtering of the five local moments (mu_x, mu_y, E[x^2], E[y^2], E[xy]) in
// bands of output rows: each band filters its input rows horizontally into a small buffer, then
// vertically, so memory stays O(band x width) however large the image. Loops run "for each tap,
// for each x" so they vectorise over x, and every value is summed in the same tap order whatever
// the banding or thread count.

double compute_ssim(const ImageF& expected, const ImageF& actual, const std::vector<uint8_t>* mask, int threads) {
    const int w = expected.width, h = expected.height;
    if (w <= 0 || h <= 0) return 1.0;
    threads = resolve_threads(threads);
    const int r = std::min(5, (std::min(w, h) - 1) / 2); // window 2r+1 <= 11, fits the image
    const int n = 2 * r + 1;
    std::vector<float> g(static_cast<size_t>(n));
    {
        double sum = 0.0;
        std::vector<double> gd(static_cast<size_t>(n));
        for (int k = 0; k < n; ++k) sum += gd[size_t(k)] = std::exp(-double((k - r) * (k - r)) / (2.0 * 1.5 * 1.5));
        for (int k = 0; k < n; ++k) g[size_t(k)] = float(gd[size_t(k)] / sum);
    }
    // Luminance; non-finite reads as 0.
    std::vector<float> yx(size_t(w) * size_t(h)), yy(size_t(w) * size_t(h));
    parallel_rows(h, threads, [&](int y) {
        for (int x = 0; x < w; ++x) {
            const size_t i = size_t(y) * size_t(w) + size_t(x);
            auto lum = [](const float* p) {
                const float v = 0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2];
                return is_finite_bits(v) ? v : 0.0f;
            };
            yx[i] = lum(expected.rgba.data() + i * 4);
            yy[i] = lum(actual.rgba.data() + i * 4);
        }
    });

    const int ow = w - 2 * r; // output columns x in [r, w - r)
    const int oh = h - 2 * r; // output rows y in [r, h - r)
    constexpr int band = 32;
    const int bands = (oh + band - 1) / band;
    std::vector<double> row_sum(size_t(oh), 0.0);
    std::vector<uint32_t> row_count(size_t(oh), 0);
    const float c1 = float((0.01 * 1.0) * (0.01 * 1.0)), c2 = float((0.03 * 1.0) * (0.03 * 1.0));

    parallel_rows(bands, threads, [&](int bi) {
        const int o0 = bi * band, o1 = std::min(oh, o0 + band); // output rows (relative to r)
        const int in_rows = (o1 - o0) + 2 * r;                  // input rows o0 .. o1 + 2r
        std::vector<float> hb(size_t(5) * size_t(in_rows) * size_t(ow), 0.0f);
        auto hrow = [&](int q, int i) { return hb.data() + (size_t(q) * size_t(in_rows) + size_t(i)) * size_t(ow); };
        for (int i = 0; i < in_rows; ++i) {
            const float* px = yx.data() + size_t(o0 + i) * size_t(w);
            const float* py = yy.data() + size_t(o0 + i) * size_t(w);
            float *mx = hrow(0, i), *my = hrow(1, i), *sxx = hrow(2, i), *syy = hrow(3, i), *sxy = hrow(4, i);
            for (int k = 0; k < n; ++k) {
                const float gk = g[size_t(k)];
                for (int x = 0; x < ow; ++x) {
                    const float vx = px[x + k], vy = py[x + k];
                    mx[x] += gk * vx;
                    my[x] += gk * vy;
                    sxx[x] += gk * (vx * vx);
                    syy[x] += gk * (vy * vy);
                    sxy[x] += gk * (vx * vy);
                }
            }
        }
        std::vector<float> v(size_t(5) * size_t(ow));
        for (int o = o0; o < o1; ++o) {
            std::fill(v.begin(), v.end(), 0.0f);
            float *mx = v.data(), *my = mx + ow, *sxx = my + ow, *syy = sxx + ow, *sxy = syy + ow;
            for (int k = 0; k < n; ++k) {
                const float gk = g[size_t(k)];
                const int i = o - o0 + k;
                const float *hx = hrow(0, i), *hy = hrow(1, i), *hxx = hrow(2, i), *hyy = hrow(3, i), *hxy = hrow(4, i);
                for (int x = 0; x < ow; ++x) {
                    mx[x] += gk * hx[x];
                    my[x] += gk * hy[x];
                    sxx[x] += gk * hxx[x];
                    syy[x] += gk * hyy[x];
                    sxy[x] += gk * hxy[x];
                }
            }
            const int y = o + r; // image row of the window centre
            const uint8_t* mrow = mask ? mask->data() + size_t(y) * size_t(w) + size_t(r) : nullptr;
            double sum = 0.0;
            uint32_t count = 0;
            for (int x = 0; x < ow; ++x) {
                if (mrow && mrow[x]) continue;
                const float ux = mx[x], uy = my[x];
                const float vx = sxx[x] - ux * ux, vy = syy[x] - uy * uy, cxy = sxy[x] - ux * uy;
                const float s =
                    ((2.0f * ux * uy + c1) * (2.0f * cxy + c2)) / ((ux * ux + uy * uy + c1) * (vx + vy + c2));
                sum += double(s);
                ++count;
            }
            row_sum[size_t(o)] = sum;
            row_count[size_t(o)] = count;
        }
    });
    double sum = 0.0;
    uint64_t count = 0;
    for (int o = 0; o < oh; ++o) {
        sum += row_sum[size_t(o)];
        count += row_count[size_t(o)];
    }
    return count ? sum / double(count) : 1.0;
}

std::vector<float> pixel_error(const ImageF& expected, const ImageF& actual, int channels,
                               const std::vector<uint8_t>* mask, int threads) {
    const int w = expected.width, h = expected.height;
    channels = std::clamp(channels, 1, 4);
    std::vector<float> e(size_t(w) * size_t(h), 0.0f);
    parallel_rows(h, resolve_threads(threads), [&](int y) {
        for (int x = 0; x < w; ++x) {
            const size_t i = size_t(y) * size_t(w) + size_t(x);
            if (mask && (*mask)[i]) continue;
            bool mismatch = false;
            float worst = 0.0f;
            for (int c = 0; c < channels; ++c)
                worst = std::max(
                    worst, element_diff(expected.rgba[i * 4 + size_t(c)], actual.rgba[i * 4 + size_t(c)], mismatch));
            e[i] = mismatch ? std::numeric_limits<float>::infinity() : worst;
        }
    });
    return e;
}

} // namespace glint
