#include "cli/args.h"
#include "cli/commands.h"
#include "cli/scene_flags.h"

#include "io/image_io.h"
#include "io/output_file.h"
#include "truth/ground_truth.h"

#include <cstdio>

namespace glint::cli {

namespace {

const std::vector<OptionSpec> kOwnSpecs = {
    {"--output", "-o", "OUT.png", "PNG to write (8-bit, linear unless --srgb)"},
    {"--float", "", "OUT.pfm", "also write the float image (PFM, linear)"},
    {"--tolerance", "", "E", "convergence of area-light integrals per channel (default 1e-6)"},
    {"--shadow-tolerance", "", "E",
     "with shadows: convergence of the adaptive integral of an area light that casts (default 2e-4)"},
    {"--threads", "", "N", "worker threads (default: all cores)"},
    {"--quiet", "-q", "", "print nothing on success"},
};

// The scene flags apply as in glint render (the shading mode does not matter to the truth).
const std::vector<OptionSpec> kSpecs = concat(kOwnSpecs, scene_flag_specs());

} // namespace

int run_truth(const std::vector<std::string>& argv) {
    auto parsed = parse_args(argv, kSpecs, "glint truth");
    if (!parsed) return report_usage(parsed.error());
    const Args& args = *parsed;
    if (args.help) {
        std::fputs(format_help("glint truth SCENE -o OUT.png [--float OUT.pfm] [options]",
                               "Renders the ground truth on the CPU in double precision: camera rays at the pixel "
                               "centres against the exact surfaces (analytic sphere, plane, disk, cylinder, torus, "
                               "box; triangles with interpolated normals otherwise), the same lighting model as "
                               "the shaders, and area lights integrated over their area until converged.",
                               kSpecs)
                       .c_str(),
                   stdout);
        return 0;
    }
    if (args.positional.size() != 1)
        return report_usage(input_error("glint truth: expected exactly one scene file (see glint truth --help)"));
    auto png = args.get("--output");
    auto pfm = args.get("--float");
    if (!png && !pfm)
        return report_usage(input_error("glint truth: nothing to write: give -o OUT.png and/or --float OUT.pfm"));
    if (Status s = check_scene_flags(args); !s) return report_usage(s.error());
    for (const auto& out : {png, pfm}) // refused before the (long) work, and before either is written
        if (out)
            if (auto c = check_output_target(*out); !c) return report(c.error());
    auto scene = load_scene_with_flags(args.positional[0], args, args.has("--quiet"));
    if (!scene) return report(scene.error());
    TruthOptions options;
    if (auto v = args.get("--tolerance")) {
        auto e = parse_double(*v, "--tolerance", 1e-12, 1.0);
        if (!e) return report_usage(e.error());
        options.tolerance = *e;
    }
    if (auto v = args.get("--threads")) {
        auto n = parse_int(*v, "--threads", 1, 1024);
        if (!n) return report_usage(n.error());
        options.threads = int(*n);
    }
    if (auto v = args.get("--shadow-tolerance")) {
        auto e = parse_double(*v, "--shadow-tolerance", 1e-9, 1.0);
        if (!e) return report_usage(e.error());
        options.shadow_tolerance = *e;
    }
    GroundTruth truth = render_ground_truth(*scene, options);
    if (png) {
        if (Status s = write_png(*png, to_image8(truth.image, scene->render.srgb)); !s) return report_output(s.error());
    }
    if (pfm) {
        if (Status s = write_pfm(*pfm, truth.image); !s) return report_output(s.error());
    }
    if (!args.has("--quiet"))
        std::printf(
            "%s: truth %dx%d in %.0f ms, %zu area-light integrals (highest order %d, %zu not converged to %g)\n",
            args.positional[0].c_str(), scene->render.width, scene->render.height, truth.stats.ms,
            truth.stats.integrals, truth.stats.highest_order, truth.stats.unconverged, options.tolerance);
    if (!args.has("--quiet") && scene_has_shadows(*scene))
        std::printf("  shadows: exact shadow rays; %zu adaptive area-light integrals to %g (%zu evaluations, at most "
                    "%zu cells)\n",
                    truth.stats.shadow_integrals, options.shadow_tolerance, truth.stats.shadow_evaluations,
                    truth.stats.most_cells);
    return 0;
}

} // namespace glint::cli
