#include "cli/args.h"
#include "cli/commands.h"

#include "io/image_io.h"
#include "io/model.h"
#include "io/model_scene.h"
#include "io/scene_defaults.h"
#include "io/scene_json.h"

#include <glint/renderer.h>

#include <cstdio>
#include <filesystem>

namespace glint::cli {

namespace {

const std::vector<OptionSpec> kSpecs = {
    {"--output", "-o", "OUT.png", "PNG to write (8-bit RGBA, linear unless --srgb)"},
    {"--float", "", "OUT.pfm", "also write a float image (PFM, linear, clamped to [0,1])"},
    {"--shading", "", "MODE", "flat | gouraud | phong"},
    {"--specular", "", "MODEL", "phong ((R.V)^n) | blinn ((N.H)^n, as OpenGL)"},
    {"--viewer", "", "VIEWER", "local | infinite"},
    {"--two-sided", "", "", "light back faces with the flipped normal"},
    {"--flat-convention", "", "RULE", "centroid (light each polygon at its centroid) | provoking (GL_FLAT)"},
    {"--no-gouraud-specular", "", "", "Gouraud without the specular term (the lecture's textbook variant)"},
    {"--size", "", "WxH", "image size, e.g. 1024x768"},
    {"--msaa", "", "N", "1 or 4 samples per pixel"},
    {"--area-samples", "", "N", "point samples per area light (overrides the scene)"},
    {"--srgb", "", "", "encode the PNG as sRGB (colours are linear otherwise, like OpenGL)"},
    {"--compat", "", "MODE", "gl: reproduce OpenGL fixed-function (Blinn, GL defaults, clamped vertex colours)"},
    {"--device", "", "NAME|INDEX", "Vulkan device (default: lavapipe, the CPU device; see glint info)"},
    {"--no-pipeline-cache", "", "", "do not read or write the on-disk VkPipelineCache"},
    {"--quiet", "-q", "", "print nothing on success"},
};

template <class E>
Result<E> parse_enum(const std::string& flag, const std::string& value,
                     std::initializer_list<std::pair<const char*, E>> choices) {
    std::string names;
    for (const auto& [name, e] : choices) {
        if (value == name) return e;
        names += names.empty() ? name : std::string(" | ") + name;
    }
    return input_error(flag + ": expected " + names + ", got '" + value + "'");
}

const char* shading_name(Shading s) {
    return s == Shading::flat ? "flat" : s == Shading::gouraud ? "gouraud" : "phong";
}

// Flags override the scene file (which was loaded with the --compat defaults).
Status apply_flags(const Args& args, Scene& scene) {
    RenderSettings& r = scene.render;
    if (auto v = args.get("--shading")) {
        auto e = parse_enum<Shading>("--shading", *v, {{"flat", Shading::flat}, {"gouraud", Shading::gouraud}, {"phong", Shading::phong}});
        if (!e) return e.error();
        r.shading = *e;
    }
    if (auto v = args.get("--specular")) {
        auto e = parse_enum<SpecularModel>("--specular", *v, {{"phong", SpecularModel::phong}, {"blinn", SpecularModel::blinn}});
        if (!e) return e.error();
        r.specular = *e;
    }
    if (auto v = args.get("--viewer")) {
        auto e = parse_enum<Viewer>("--viewer", *v, {{"local", Viewer::local}, {"infinite", Viewer::infinite}});
        if (!e) return e.error();
        r.viewer = *e;
    }
    if (auto v = args.get("--flat-convention")) {
        auto e = parse_enum<FlatConvention>("--flat-convention", *v,
                                            {{"centroid", FlatConvention::centroid}, {"provoking", FlatConvention::provoking}});
        if (!e) return e.error();
        r.flat_convention = *e;
    }
    if (args.has("--two-sided")) r.two_sided = true;
    if (args.has("--no-gouraud-specular")) r.gouraud_specular = false;
    if (args.has("--srgb")) r.srgb = true;
    if (auto v = args.get("--size")) {
        auto x = v->find('x');
        if (x == std::string::npos) return input_error("--size: expected WxH such as 512x512, got '" + *v + "'");
        auto w = parse_int(v->substr(0, x), "--size width", 1, 16384);
        if (!w) return w.error();
        auto h = parse_int(v->substr(x + 1), "--size height", 1, 16384);
        if (!h) return h.error();
        r.width = int(*w);
        r.height = int(*h);
    }
    if (auto v = args.get("--msaa")) {
        auto n = parse_int(*v, "--msaa", 1, 4);
        if (!n) return n.error();
        if (*n != 1 && *n != 4) return input_error("--msaa: expected 1 or 4, got '" + *v + "'");
        r.msaa = int(*n);
    }
    if (auto v = args.get("--area-samples")) {
        auto n = parse_int(*v, "--area-samples", 1, 4096);
        if (!n) return n.error();
        r.area_samples = int(*n);
    }
    return Ok{};
}

bool is_model_file(const std::filesystem::path& p) {
    std::string e = p.extension().string();
    for (char& c : e) c = char(std::tolower(static_cast<unsigned char>(c)));
    return e == ".gltf" || e == ".glb" || e == ".obj";
}

// A model file rendered directly: scene_from_model's defaults, then --compat's render defaults
// (a model file has no render section to keep).
// The model's warnings (features it ignored) go to stderr unless `quiet`.
Result<Scene> load_model_scene(const std::filesystem::path& path, Compat compat, bool quiet) {
    auto model = load_model(path);
    if (!model) return model.error();
    for (const std::string& w : model->warnings) {
        if (!quiet) std::fprintf(stderr, "glint: %s: warning: %s\n", path.string().c_str(), w.c_str());
    }
    auto scene = scene_from_model(*model, path);
    if (!scene) return scene;
    SceneDefaults d = scene_defaults(compat);
    RenderSettings& r = scene->render;
    r.viewer = d.viewer;
    r.specular = d.specular;
    r.flat_convention = d.flat_convention;
    r.clamp_vertex_colors = d.clamp_vertex_colors;
    return scene;
}

Status check_extension(const std::string& flag, const std::filesystem::path& p, const char* ext) {
    std::string e = p.extension().string();
    for (char& c : e) c = char(std::tolower(static_cast<unsigned char>(c)));
    if (e != ext) return input_error(flag + " " + p.string() + ": expected a " + ext + " file name");
    return Ok{};
}

} // namespace

int run_render(const std::vector<std::string>& argv) {
    auto parsed = parse_args(argv, kSpecs, "glint render");
    if (!parsed) return report(parsed.error());
    const Args& args = *parsed;
    if (args.help) {
        std::fputs(format_help("glint render SCENE -o OUT.png [options]",
                               "Renders SCENE (a glint scene .json, or a model file: .gltf, .glb, .obj) offscreen "
                               "with Vulkan and writes a PNG and/or a float image. A model file gets a camera framing "
                               "it and, if it has no lights, a default light rig (docs/scene-format.md). Options "
                               "override the scene file. Output files are written whole or not at all.",
                               kSpecs).c_str(), stdout);
        return 0;
    }
    if (args.positional.size() != 1)
        return report(input_error("glint render: expected exactly one scene file (see glint render --help)"));
    auto png = args.get("--output");
    auto pfm = args.get("--float");
    if (!png && !pfm) return report(input_error("glint render: nothing to write: give -o OUT.png and/or --float OUT.pfm"));
    if (png) if (Status s = check_extension("-o", *png, ".png"); !s) return report(s.error());
    if (pfm) if (Status s = check_extension("--float", *pfm, ".pfm"); !s) return report(s.error());

    LoadOptions load;
    if (auto v = args.get("--compat")) {
        auto e = parse_enum<Compat>("--compat", *v, {{"gl", Compat::gl}, {"none", Compat::none}});
        if (!e) return report(e.error());
        load.compat = *e;
    }
    const std::filesystem::path input = args.positional[0];
    auto scene = is_model_file(input) ? load_model_scene(input, load.compat, args.has("--quiet")) : load_scene(input, load);
    if (!scene) return report(scene.error());
    if (Status s = apply_flags(args, *scene); !s) return report(s.error());

    RendererOptions options;
    options.device.device = args.get("--device").value_or("");
    options.pipeline_cache = !args.has("--no-pipeline-cache");
    auto renderer = Renderer::create(options);
    if (!renderer) return report(renderer.error());
    Renderer& r = **renderer;

    int code = 0;
    if (png) {
        auto image = r.render(*scene);
        if (!image) return check_validation(r.validation_messages(), report(image.error()));
        if (Status s = write_png(*png, *image); !s) return check_validation(r.validation_messages(), report(s.error()));
    }
    if (pfm) {
        auto image = r.render_float(*scene);
        if (!image) return check_validation(r.validation_messages(), report(image.error()));
        if (Status s = write_pfm(*pfm, *image); !s) return check_validation(r.validation_messages(), report(s.error()));
    }
    if (!args.has("--quiet")) {
        const FrameStats& st = r.stats();
        std::printf("%s: %dx%d %s on %s, %u triangles, %u lights, prepare %.1f ms, draw %.1f ms -> %s%s%s\n",
                    args.positional[0].c_str(), scene->render.width, scene->render.height,
                    shading_name(scene->render.shading), r.device().name.c_str(), st.triangles, st.lights,
                    st.prepare_ms, st.draw_ms, png ? png->c_str() : "", png && pfm ? ", " : "", pfm ? pfm->c_str() : "");
    }
    return check_validation(r.validation_messages(), code);
}

} // namespace glint::cli
