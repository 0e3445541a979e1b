// Frame-to-frame stability of a rendering method against the ground truth, while a light or an
// object moves (accuracy/motion.h). A still image can be close to the truth and still look wrong in
// motion: Gouraud's highlight swims from vertex to vertex and pops, a spot's edge crawls along the
// polygon edges, flat facets flash as a light or an edge passes. Each metric below compares the
// method's change from one frame to the next with the truth's change over the same step, so that
// what the truth itself does (a highlight that really moves) is not counted.
//
// Definitions (frame k of K; all luminances Y = 0.2126 R + 0.7152 G + 0.0722 B of the stored linear
// values, clamped to [0,1] as rendered, the Rec. 709 weights compute_ssim uses; reported in 1/255):
// - Domain D(k): pixels the truth covers with an object and that are not silhouette pixels
//   (truth/ground_truth.h's silhouette_mask), and that the method does not leave at the background
//   colour (a polygon silhouette lies inside the exact one). Pair metrics use D(k-1) and D(k).
// - Peak P(k) = max Y over D(k); median M(k); minimum m(k).
// - Flicker (peak highlight intensity): f(k) = (P_m(k) - P_m(k-1)) - (P_t(k) - P_t(k-1)), k >= 1.
//   Reported: RMS over k, and the largest |f| ("pop"); and the swing, max - min over k of
//   P_m(k) - P_t(k), how far the peak wanders relative to the truth's whatever the frame rate.
// - Highlight position: the centroid of the pixels of D(k) weighted by max(0, Y - (P + M)/2), each
//   image with its own P and M (the brightest part of what the method shows), in pixels, pixel
//   centres at x + 0.5. An image has a highlight when P - M >= 2/255. Position error
//   e(k) = |c_m(k) - c_t(k)|; step error s(k) = |(c_m(k) - c_m(k-1)) - (c_t(k) - c_t(k-1))|, the
//   jitter of the motion itself. Frames where either image has no highlight are left out (counted).
// - Lit area (spot edge): L(k) = pixels of D(k) with Y > tau(k), tau(k) = (P_t(k) + m_t(k)) / 2
//   (the truth's, used for both images), defined when P_t - m_t >= 4/255. The truth's edge length
//   B(k) = pixels of L_t(k) with a 4-neighbour in D(k) outside L_t(k). Edge offset
//   o(k) = |L_m(k) xor L_t(k)| / B(k) pixels: the mean distance between the two edges along the
//   truth's edge. Edge crawl c(k) = (|L_m(k) xor L_m(k-1)| - |L_t(k) xor L_t(k-1)|) / B(k) pixels per
//   frame (both counted on D(k-1) and D(k)): how much farther the method's edge moved in this
//   step than the truth's; defined when the method lights some pixel in both frames (a method
//   that shows no edge at all is measured by the offset). Reported: mean and max offset, RMS and
//   max |crawl|.
// - Flash (flat facets): F(k) = max(0, max over p in D(k-1) and D(k) of
//   |Y_m(p,k) - Y_m(p,k-1)| - |Y_t(p,k) - Y_t(p,k-1)|), the largest single-frame jump of any pixel
//   beyond the truth's own jump there. Only the excess counts: a method that stays still where the
//   truth changes (a missed highlight) is not flashing, and the other metrics measure it.
//   Reported: max and RMS over k, and the flashing area: the mean over k of the share (%) of
//   D(k-1) and D(k) whose excess jump is over 8/255 (a small pop of many pixels and a large pop of
//   a few read apart).
// - Mean error: mean |Y_m - Y_t| over D(k), averaged over frames (context for the above).
#pragma once

#include <glint/image.h>
#include <glint/scene.h>

#include "truth/ground_truth.h"

#include <cstdint>
#include <limits>
#include <vector>

namespace glint {

inline constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();

// The truth's side of one frame, computed once and shared by every method's meter.
struct TruthFrame {
    int width = 0, height = 0;
    std::vector<float> luminance;  // Y per pixel
    std::vector<uint8_t> interior; // 1: covered by an object and not a silhouette pixel
};
TruthFrame make_truth_frame(const GroundTruth& truth);

// One method at frame k. Step metrics (flicker, step_error, edge_crawl, flash) refer to the step
// from k-1 to k and are NaN at k = 0; every metric is NaN where the definitions above leave it out.
struct StabilityFrame {
    int frame = 0;
    double peak = 0, truth_peak = 0;   // 1/255
    double flicker = kNoValue;         // 1/255
    double x = kNoValue, y = kNoValue; // highlight centroid, px
    double truth_x = kNoValue, truth_y = kNoValue;
    double position_error = kNoValue; // px
    double step_error = kNoValue;     // px
    double edge_offset = kNoValue;    // px
    double edge_crawl = kNoValue;     // px per frame, signed
    double flash = kNoValue;          // 1/255
    double flash_area = kNoValue;     // % of the pair's domain
    double mean_error = 0;            // 1/255
};

struct StabilitySummary {
    int frames = 0;
    double flicker_rms = 0, flicker_max = 0;          // 1/255
    double peak_swing = 0;                            // 1/255
    double position_rms = 0, position_max = 0;        // px
    double step_rms = 0, step_max = 0;                // px
    double edge_offset_mean = 0, edge_offset_max = 0; // px
    double crawl_rms = 0, crawl_max = 0;              // px per frame
    double flash_rms = 0, flash_max = 0;              // 1/255
    double flash_area = 0;                            // %
    double mean_error = 0;                            // 1/255
    int highlight_frames = 0;                         // frames with a position error
    int edge_frames = 0;                              // frames with an edge offset
};

// Feeds one method's frames in order and keeps only the previous frame.
class StabilityMeter {
public:
    explicit StabilityMeter(dvec3 background) : background_(background) {}
    // Frame k = the number of frames added before. Requires equal sizes.
    const StabilityFrame& add(const ImageF& method, const TruthFrame& truth);
    const std::vector<StabilityFrame>& frames() const { return frames_; }
    StabilitySummary summary() const;

private:
    dvec3 background_;
    std::vector<StabilityFrame> frames_;
    // The previous frame: luminances, domain and lit masks.
    std::vector<float> prev_method_, prev_truth_;
    std::vector<uint8_t> prev_domain_, prev_lit_method_, prev_lit_truth_;
    bool prev_has_edge_ = false, prev_method_lit_ = false;
};

} // namespace glint
