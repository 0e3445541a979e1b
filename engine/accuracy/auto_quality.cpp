#include "accuracy/auto_quality.h"

#include "model/shadow_maps.h"
#include "scene/area_light.h"
#include "scene/tessellation_level.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace glint {

namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

// The work model, in units of one Phong light evaluation at one pixel (about 1e-5 ms on the
// 2-core CI machine's lavapipe). The weights come from scripts/fit_work_model.py (a sphere at
// levels 8..128, 1 and 16 lights, 1x and 4x MSAA, 512x512, fastest of 25 warm frames, each weight
// from one controlled pair of frames): a Gouraud vertex-light costs about 2 Phong pixel-lights, a
// flat polygon-light 4 (every corner of the polygon runs the lit branch), rasterising a covered
// pixel about 0.5, a triangle about 30, and more as triangles shrink below a few pixels (65k
// triangles cost 60x what 4k do, not 16x); 4x MSAA costs about 7 per image pixel and 3x the Phong
// shading (lavapipe shades partly covered pixels per sample).
constexpr double kFlatPolygonLight = 4.0, kGouraudVertexLight = 2.0, kPhongPixelLight = 1.0;
constexpr double kMsaaPhong = 3.0;
constexpr double kCoveredPixel = 0.5, kTriangle = 30.0, kSmallTriangles = 4000.0;
constexpr double kMsaaWorkPerPixel = 7.0;
constexpr double kUnitMs = 1e-5;

struct Plan {
    std::vector<size_t> object_option; // index into ObjectErrors::options
    std::vector<size_t> light_option;  // index into LightErrors::options
    double error = 0, work = 0;
};

double lights_of(const ErrorModel& m, const Plan& p) {
    double n = m.fixed_lights;
    for (size_t l = 0; l < m.lights.size(); ++l) n += m.lights[l].options[p.light_option[l]].samples;
    return std::max(n, 1.0);
}

// Cost of one light at the option's evaluation points.
double per_light(const ObjectOption& c, int msaa) {
    switch (c.shading) {
    case Shading::flat:
        return kFlatPolygonLight * c.points;
    case Shading::gouraud:
        return kGouraudVertexLight * c.points;
    case Shading::phong:
        return kPhongPixelLight * c.points * (msaa == 4 ? kMsaaPhong : 1.0);
    }
    return c.points;
}

double object_work(const ObjectErrors& o, const ObjectOption& c, double lights, int msaa) {
    return lights * per_light(c, msaa) + kCoveredPixel * o.pixels +
           kTriangle * c.triangles * std::max(1.0, std::sqrt(c.triangles / kSmallTriangles));
}

void evaluate(const ErrorModel& m, Plan& p, double image_pixels) {
    const double lights = lights_of(m, p);
    p.error = p.work = 0;
    for (size_t o = 0; o < m.objects.size(); ++o) {
        const ObjectOption& c = m.objects[o].options[p.object_option[o]];
        p.error += c.error;
        p.work += object_work(m.objects[o], c, lights, m.msaa);
    }
    for (size_t l = 0; l < m.lights.size(); ++l) p.error += m.lights[l].options[p.light_option[l]].error;
    if (m.msaa == 4) p.work += kMsaaWorkPerPixel * image_pixels;
}

// Each choice minimises work + lambda * error, the objects given the lights' counts and the
// lights given the objects' evaluation points (two rounds).
Plan plan_for(const ErrorModel& m, double lambda, double image_pixels) {
    Plan p;
    p.object_option.assign(m.objects.size(), 0);
    p.light_option.assign(m.lights.size(), 0);
    for (size_t l = 0; l < m.lights.size(); ++l) p.light_option[l] = m.lights[l].options.size() / 2;
    for (int round = 0; round < 2; ++round) {
        const double lights = lights_of(m, p);
        double points = 0;
        for (size_t o = 0; o < m.objects.size(); ++o) {
            const ObjectErrors& oe = m.objects[o];
            double best = 1e300;
            for (size_t k = 0; k < oe.options.size(); ++k) {
                double v = object_work(oe, oe.options[k], lights, m.msaa) + lambda * oe.options[k].error;
                if (v < best) {
                    best = v;
                    p.object_option[o] = k;
                }
            }
            points += per_light(oe.options[p.object_option[o]], m.msaa);
        }
        for (size_t l = 0; l < m.lights.size(); ++l) {
            const LightErrors& le = m.lights[l];
            double best = 1e300;
            for (size_t k = 0; k < le.options.size(); ++k) {
                double v = le.options[k].samples * points + lambda * le.options[k].error;
                if (v < best) {
                    best = v;
                    p.light_option[l] = k;
                }
            }
        }
    }
    evaluate(m, p, image_pixels);
    return p;
}

// The cheapest plan under `target` for fixed light options, exactly up to the error grid: a
// multiple-choice knapsack over the objects by dynamic programming, each option's error rounded
// up to a grid of target/kBuckets (so the plan's true predicted error is within the target).
constexpr int kBuckets = 2000;
bool knapsack(const ErrorModel& m, Plan& p, double target, double image_pixels) {
    double budget = target;
    for (size_t l = 0; l < m.lights.size(); ++l) budget -= m.lights[l].options[p.light_option[l]].error;
    if (budget < 0) return false;
    const double lights = lights_of(m, p), cell = std::max(budget, 1e-12) / kBuckets;
    const double inf = 1e300;
    std::vector<double> dp(kBuckets + 1, 0.0), next(kBuckets + 1);
    for (size_t o = 0; o < m.objects.size(); ++o) {
        const ObjectErrors& oe = m.objects[o];
        std::fill(next.begin(), next.end(), inf);
        for (size_t k = 0; k < oe.options.size(); ++k) {
            const double w = object_work(oe, oe.options[k], lights, m.msaa);
            const double cells = std::ceil(oe.options[k].error / cell - 1e-9);
            if (cells > kBuckets) continue;
            const int c = int(cells);
            for (int b = c; b <= kBuckets; ++b) next[b] = std::min(next[b], dp[b - c] + w);
        }
        // dp[b]: the least work with error at most b cells (monotone in b).
        for (int b = 1; b <= kBuckets; ++b) next[b] = std::min(next[b], next[b - 1]);
        dp.swap(next);
        if (dp[kBuckets] >= inf) return false;
    }
    // Walk back: at each object, find the option and the budget left that give dp's value.
    int b = kBuckets;
    std::vector<size_t> chosen(m.objects.size(), 0);
    for (size_t o = m.objects.size(); o-- > 0;) {
        const ObjectErrors& oe = m.objects[o];
        // Recompute the previous layer's table (cheap for the few objects a scene has).
        std::vector<double> prev(kBuckets + 1, 0.0), cur(kBuckets + 1);
        for (size_t q = 0; q < o; ++q) {
            std::fill(cur.begin(), cur.end(), inf);
            for (size_t k = 0; k < m.objects[q].options.size(); ++k) {
                const double w = object_work(m.objects[q], m.objects[q].options[k], lights, m.msaa);
                const double cells = std::ceil(m.objects[q].options[k].error / cell - 1e-9);
                if (cells > kBuckets) continue;
                for (int x = int(cells); x <= kBuckets; ++x) cur[x] = std::min(cur[x], prev[x - int(cells)] + w);
            }
            for (int x = 1; x <= kBuckets; ++x) cur[x] = std::min(cur[x], cur[x - 1]);
            prev.swap(cur);
        }
        double best = inf;
        int best_cells = 0;
        for (size_t k = 0; k < oe.options.size(); ++k) {
            const double w = object_work(oe, oe.options[k], lights, m.msaa);
            const double cells = std::ceil(oe.options[k].error / cell - 1e-9);
            if (cells > b) continue;
            if (prev[b - int(cells)] + w < best) {
                best = prev[b - int(cells)] + w;
                chosen[o] = k;
                best_cells = int(cells);
            }
        }
        b -= best_cells;
    }
    p.object_option = chosen;
    evaluate(m, p, image_pixels);
    return true;
}

// The cheapest plan whose predicted error is at most `target` (or the most accurate one): the
// knapsack for every combination of the area lights' sample counts when there are few, else the
// Lagrangian search (each option minimising work + lambda * error, lambda bisected).
Plan cheapest_under(const ErrorModel& m, double target, double image_pixels, bool* met) {
    Plan hi = plan_for(m, 1e15, image_pixels);
    *met = hi.error <= target;
    if (!*met) return hi;
    size_t combos = 1, options = 0;
    for (const LightErrors& l : m.lights) combos *= l.options.size();
    for (const ObjectErrors& o : m.objects) options += o.options.size();
    if (combos <= 512 && double(combos) * double(options) * kBuckets * std::max<size_t>(m.objects.size(), 1) <= 4e8) {
        Plan best = hi;
        std::vector<size_t> idx(m.lights.size(), 0);
        for (size_t c = 0; c < combos; ++c) {
            size_t r = c;
            for (size_t l = 0; l < m.lights.size(); ++l) {
                idx[l] = r % m.lights[l].options.size();
                r /= m.lights[l].options.size();
            }
            Plan p;
            p.light_option = idx;
            if (knapsack(m, p, target, image_pixels) && p.error <= target && p.work < best.work) best = p;
        }
        return best;
    }
    Plan lo = plan_for(m, 0.0, image_pixels);
    if (lo.error <= target) return lo;
    double a = -6, b = 15; // log10 lambda
    Plan best = hi;
    for (int i = 0; i < 48; ++i) {
        double mid = 0.5 * (a + b);
        Plan p = plan_for(m, std::pow(10.0, mid), image_pixels);
        if (p.error <= target) {
            if (p.work < best.work) best = p;
            b = mid;
        } else {
            a = mid;
        }
    }
    return best;
}

std::string option_label(const ObjectOption& c) {
    return std::string(shading_name(c.shading)) + (c.level > 0 ? " L" + std::to_string(c.level) : "");
}

} // namespace

Scene apply_choice(const Scene& scene, const AutoQualityChoice& c) {
    Scene s = scene;
    s.render.msaa = c.msaa;
    s.render.area_samples = 0;
    for (size_t o = 0; o < c.objects.size() && o < s.objects.size(); ++o) {
        s.objects[o].shading = c.objects[o].shading;
        s.objects[o].shape = retessellate(scene.objects[o].shape, c.objects[o].level);
    }
    for (const LightChoice& l : c.lights) s.lights[l.light] = with_sample_count(scene.lights[l.light], l.samples);
    if (c.shadows) {
        s.render.shadows.resolution = c.shadow_resolution;
        s.render.shadows.filter = c.shadow_filter;
    }
    return s;
}

namespace {

struct Candidate {
    ErrorModel model;
    Plan plan;
    bool met = false;
    double shadow_work = 0; // the shadow passes and lookups, for this plan
    double total() const { return plan.work + shadow_work; }
};

// The 1x and (image scope) 4x MSAA plans for `scene` as it stands: the cheapest that meets the
// target, else the most accurate.
Candidate plan_scene(const Scene& scene, const AutoQualityOptions& opt, const ErrorModelOptions& mo, double target,
                     double image_pixels) {
    std::vector<int> msaas{1};
    if (opt.image_scope && opt.try_msaa) msaas.push_back(4);
    std::vector<Candidate> candidates;
    for (int msaa : msaas) {
        // MSAA's own work (kMsaaWorkPerPixel per pixel) is a floor under any 4x plan: when the
        // 1x plan meets E for less, 4x cannot be cheaper, and is not predicted at all.
        if (msaa == 4 && candidates[0].met && candidates[0].plan.work <= kMsaaWorkPerPixel * image_pixels) break;
        Candidate c{predict_errors(scene, msaa, mo), {}, false, 0};
        c.plan = cheapest_under(c.model, target, image_pixels, &c.met);
        candidates.push_back(std::move(c));
    }
    size_t pick = 0;
    for (size_t i = 1; i < candidates.size(); ++i) {
        const Candidate &a = candidates[pick], &b = candidates[i];
        if ((b.met && !a.met) || (b.met == a.met && (b.met ? b.plan.work < a.plan.work : b.plan.error < a.plan.error)))
            pick = i;
    }
    return std::move(candidates[pick]);
}

// The shadow term of a plan: every layer draws the plan's triangles, every casting light is
// looked up at the plan's evaluation points.
double plan_shadow_work(const ErrorModel& m, const Plan& p, const ShadowLayerCount& layers, int resolution,
                        ShadowFilter filter) {
    double triangles = 0, points = 0;
    for (size_t o = 0; o < m.objects.size(); ++o) {
        const ObjectOption& c = m.objects[o].options[p.object_option[o]];
        triangles += c.triangles;
        points += per_light(c, m.msaa);
    }
    return shadow_pass_work(layers, resolution, filter, triangles, points);
}

struct ShadowCandidate {
    int resolution = 0;
    ShadowFilter filter = ShadowFilter::pcf;
    double pass_work = 0; // the layers' work alone (no lookups): the order of the search
};

} // namespace

Result<AutoQualityChoice> choose_quality(Renderer& renderer, const Scene& scene, const AutoQualityOptions& opt) {
    auto t0 = Clock::now();
    const double image_pixels = double(scene.render.width) * double(scene.render.height);
    const double target = opt.tolerance * opt.margin;
    ErrorModelOptions mo = opt.model;
    mo.image_scope = opt.image_scope;

    // Without shadows (or with no shadow settings to choose from) one plan; with them one per
    // (resolution, filter), cheapest shadow layers first, skipping a candidate that cannot beat the
    // best total: the least work any plan can have plus the candidate's shadow term at the fewest
    // triangles and evaluation points any plan can have is a lower bound on its total.
    const bool shadows = scene_has_shadows(scene) && !opt.shadow_resolutions.empty() && !opt.shadow_filters.empty();
    Scene planned = scene;
    Candidate chosen;
    AutoQualityChoice out;
    if (!shadows) {
        chosen = plan_scene(scene, opt, mo, target, image_pixels);
    } else {
        const ShadowLayerCount layers = count_shadow_layers(scene);
        std::vector<ShadowCandidate> shadow_options;
        for (int r : opt.shadow_resolutions)
            for (ShadowFilter f : opt.shadow_filters)
                shadow_options.push_back({r, f, shadow_pass_work(layers, r, f, 0, 0)});
        std::stable_sort(shadow_options.begin(), shadow_options.end(),
                         [](const ShadowCandidate& a, const ShadowCandidate& b) { return a.pass_work < b.pass_work; });
        bool have = false;
        double least_plan_work = 1e300, least_triangles = 1e300, least_points = 1e300;
        std::string passed;
        for (const ShadowCandidate& sc : shadow_options) {
            if (have && chosen.met &&
                least_plan_work + shadow_pass_work(layers, sc.resolution, sc.filter, least_triangles, least_points) >=
                    chosen.total())
                continue;
            Scene s = scene;
            s.render.shadows.resolution = sc.resolution;
            s.render.shadows.filter = sc.filter;
            Candidate c = plan_scene(s, opt, mo, target, image_pixels);
            c.shadow_work = plan_shadow_work(c.model, c.plan, layers, sc.resolution, sc.filter);
            // The least work any plan can have (lambda 0: every option at its cheapest) bounds
            // every later candidate's object work from below.
            least_plan_work = std::min(least_plan_work, plan_for(c.model, 0.0, image_pixels).work);
            // and the fewest triangles and evaluation points any plan can have bound its shadow
            // term (every object at its option with the fewest, at 1x).
            double triangles = 0, points = 0;
            for (const ObjectErrors& oe : c.model.objects) {
                double t = 1e300, q = 1e300;
                for (const ObjectOption& op : oe.options) {
                    t = std::min(t, op.triangles);
                    q = std::min(q, per_light(op, 1));
                }
                triangles += oe.options.empty() ? 0.0 : t;
                points += oe.options.empty() ? 0.0 : q;
            }
            least_triangles = std::min(least_triangles, triangles);
            least_points = std::min(least_points, points);
            ++out.shadow_candidates; // predicted
            const bool better =
                !have || (c.met && !chosen.met) ||
                (c.met == chosen.met && (c.met ? c.total() < chosen.total() : c.plan.error < chosen.plan.error));
            char buf[128];
            if (better) {
                if (have)
                    std::snprintf(buf, sizeof buf, "%s%d %s (%s)", passed.empty() ? "" : ", ", out.shadow_resolution,
                                  shadow_filter_name(out.shadow_filter), chosen.met ? "more work" : "misses E");
                if (have) passed += buf;
                chosen = std::move(c);
                planned = s;
                out.shadow_resolution = sc.resolution;
                out.shadow_filter = sc.filter;
                have = true;
            } else {
                std::snprintf(buf, sizeof buf, "%s%d %s (%s)", passed.empty() ? "" : ", ", sc.resolution,
                              shadow_filter_name(sc.filter), c.met ? "more work" : "misses E");
                passed += buf;
            }
        }
        out.shadows = true;
        out.shadow_work = chosen.shadow_work;
        out.shadow_why = passed.empty() ? "the only candidate" : "passed over: " + passed;
    }
    const ErrorModel& m = chosen.model;
    out.msaa = m.msaa;
    out.met = chosen.met;
    out.predict_ms = ms_since(t0);

    // The most accurate plan and the cheapest uniform one, for the report.
    {
        // Both at the chosen shadow settings, so the percentages compare like with like.
        Plan most = plan_for(m, 1e15, image_pixels);
        out.most_accurate_work = most.work + chosen.shadow_work;
        for (Shading sh : {Shading::flat, Shading::gouraud, Shading::phong})
            for (int level : mo.levels)
                for (size_t ls = 0; ls < (m.lights.empty() ? 1 : mo.light_samples.size()); ++ls) {
                    Plan p;
                    bool ok = true;
                    for (const ObjectErrors& oe : m.objects) {
                        size_t k = oe.options.size();
                        for (size_t j = 0; j < oe.options.size(); ++j)
                            if (oe.options[j].shading == sh &&
                                (oe.options[j].level == level || oe.options[j].level == 0))
                                k = j;
                        ok = ok && k < oe.options.size();
                        p.object_option.push_back(k);
                    }
                    if (!ok) continue;
                    p.light_option.assign(m.lights.size(), ls);
                    evaluate(m, p, image_pixels);
                    if (p.error <= target &&
                        (out.uniform_work == 0 || p.work + chosen.shadow_work < out.uniform_work)) {
                        out.uniform_work = p.work + chosen.shadow_work;
                        out.uniform_label =
                            configuration_label({sh, level, m.lights.empty() ? 0 : m.lights[0].options[ls].samples});
                    }
                }
    }

    auto t_verify = Clock::now();
    std::vector<dvec3> truth = sampled_truth(planned, m, mo);
    Plan plan = chosen.plan;
    auto fill = [&] {
        out.objects.clear();
        out.lights.clear();
        const double lights = lights_of(m, plan);
        for (size_t o = 0; o < m.objects.size(); ++o) {
            const ObjectErrors& oe = m.objects[o];
            const ObjectOption& c = oe.options[plan.object_option[o]];
            ObjectChoice ch{oe.name, c.shading, c.level, c.error, 0, object_work(oe, c, lights, m.msaa), {}};
            // Why: the cheaper options it passed over, with the error each would have added.
            std::string why;
            for (const ObjectOption& alt : oe.options)
                if (object_work(oe, alt, lights, m.msaa) < ch.work && alt.error > c.error &&
                    (alt.level == c.level || alt.shading == c.shading)) {
                    char buf[96];
                    std::snprintf(buf, sizeof buf, "%s%s +%.2f", why.empty() ? "" : ", ", option_label(alt).c_str(),
                                  alt.error - c.error);
                    why += buf;
                }
            ch.why = why.empty() ? "the cheapest option" : "cheaper: " + why;
            out.objects.push_back(ch);
        }
        for (size_t l = 0; l < m.lights.size(); ++l)
            out.lights.push_back({m.lights[l].light, m.lights[l].options[plan.light_option[l]].samples,
                                  m.lights[l].options[plan.light_option[l]].error});
        out.predicted = plan.error;
        out.work = plan.work + (out.shadows ? plan_shadow_work(m, plan, count_shadow_layers(planned),
                                                               out.shadow_resolution, out.shadow_filter)
                                            : 0.0);
        if (out.shadows) out.shadow_work = out.work - plan.work;
    };
    fill();
    for (;;) {
        auto img = renderer.render_float(apply_choice(scene, out));
        if (!img) return img.error();
        std::vector<double> per_object;
        out.measured = sampled_error(*img, m, truth, &per_object);
        out.image = std::move(img.value());
        for (size_t o = 0; o < out.objects.size(); ++o) out.objects[o].measured = per_object[o];
        if (out.measured <= opt.tolerance || out.repairs >= size_t(opt.max_repairs) || !out.met) break;
        // Repair: the worst object takes its next more accurate option (least extra work).
        size_t worst = size_t(std::max_element(per_object.begin(), per_object.end()) - per_object.begin());
        const ObjectErrors& oe = m.objects[worst];
        const ObjectOption& cur = oe.options[plan.object_option[worst]];
        const double lights = lights_of(m, plan);
        size_t better = plan.object_option[worst];
        double best_work = 1e300;
        for (size_t k = 0; k < oe.options.size(); ++k)
            if (oe.options[k].error < cur.error && object_work(oe, oe.options[k], lights, m.msaa) < best_work) {
                best_work = object_work(oe, oe.options[k], lights, m.msaa);
                better = k;
            }
        if (better == plan.object_option[worst]) break;
        plan.object_option[worst] = better;
        evaluate(m, plan, image_pixels);
        fill();
        ++out.repairs;
    }
    if (out.measured > opt.tolerance) out.met = false;
    out.model = m;
    out.verify_ms = ms_since(t_verify);
    out.choose_ms = ms_since(t0);

    char line[512];
    std::snprintf(
        line, sizeof line,
        "%s %.3f/255 at %zu sampled pixels (predicted %.3f, tolerance %.3f, %s scope), msaa %d; work ~%.1f ms, %.0f%% "
        "of the most accurate%s; %zu repair(s); predicting %.0f ms, verifying %.0f ms",
        out.met ? "met:" : "NOT met:", out.measured, m.samples.size(), out.predicted, opt.tolerance,
        opt.image_scope ? "image" : "interior", out.msaa, out.work * kUnitMs,
        100.0 * out.work / std::max(out.most_accurate_work, 1e-9),
        out.uniform_work > 0 ? (", " + std::to_string(int(std::lround(100.0 * out.work / out.uniform_work))) +
                                "% of the cheapest uniform choice (" + out.uniform_label + ")")
                                   .c_str()
                             : "",
        out.repairs, out.predict_ms, out.verify_ms);
    out.reason = line;
    for (const ObjectChoice& c : out.objects) {
        char buf[512];
        std::snprintf(buf, sizeof buf, "\n  %s: %s%s, predicted %.3f/255, measured %.3f/255 (%s)", c.name.c_str(),
                      shading_name(c.shading), c.level > 0 ? (" L" + std::to_string(c.level)).c_str() : "", c.predicted,
                      c.measured, c.why.c_str());
        out.reason += buf;
    }
    if (out.shadows) {
        char buf[512];
        std::snprintf(buf, sizeof buf, "\n  shadows: %d texels, %s filter, work ~%.1f ms (%zu candidate(s); %s)",
                      out.shadow_resolution, shadow_filter_name(out.shadow_filter), out.shadow_work * kUnitMs,
                      out.shadow_candidates, out.shadow_why.c_str());
        out.reason += buf;
    }
    for (const LightChoice& l : out.lights) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "\n  lights[%zu]: %d samples, predicted %.3f/255", l.light, l.samples,
                      l.predicted);
        out.reason += buf;
    }
    return out;
}

} // namespace glint
