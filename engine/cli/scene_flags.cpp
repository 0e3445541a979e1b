#include "cli/scene_flags.h"

#include "io/scene_file.h"
#include "io/sha256.h"
#include "model/tone_map.h"
#include "scene/shading_names.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>

namespace glint::cli {

namespace {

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

template <class E>
Status set_enum(const Args& args, const std::string& flag, E& target,
                std::initializer_list<std::pair<const char*, E>> choices) {
    if (auto v = args.get(flag)) {
        auto e = parse_enum<E>(flag, *v, choices);
        if (!e) return e.error();
        target = *e;
    }
    return Ok{};
}

// --shadows makes every light cast; --no-shadows makes none cast, the file's per-light "shadows"
// included, so one scene renders with and without for a comparison. The settings flags shape the
// maps of whichever lights cast (they change nothing when none does).
Status apply_shadow_flags(const Args& args, Scene& scene) {
    ShadowSettings& s = scene.render.shadows;
    if (args.has("--shadows") && args.has("--no-shadows"))
        return input_error("--shadows and --no-shadows: give one of them");
    if (args.has("--shadows")) s.all = true;
    if (args.has("--no-shadows")) {
        s.all = false;
        for (Light& l : scene.lights) l.shadows = false;
    }
    if (auto v = args.get("--shadow-resolution")) {
        auto n = parse_int(*v, "--shadow-resolution (texels per side)", kMinShadowResolution, kMaxShadowResolution);
        if (!n) return n.error();
        s.resolution = int(*n);
    }
    for (auto [flag, target] : {std::pair{"--shadow-bias", &s.bias}, std::pair{"--shadow-slope-bias", &s.slope_bias}}) {
        if (auto v = args.get(flag)) {
            auto b = parse_double(*v, std::string(flag) + " (texels)", 0.0, kMaxShadowBias);
            if (!b) return b.error();
            *target = *b;
        }
    }
    if (Status st = set_enum<ShadowFilter>(
            args, "--shadow-filter", s.filter,
            {{"none", ShadowFilter::none}, {"pcf", ShadowFilter::pcf}, {"smooth", ShadowFilter::smooth}});
        !st)
        return st;
    return set_enum<AreaShadows>(args, "--area-shadows", s.area,
                                 {{"per-sample", AreaShadows::per_sample}, {"shared", AreaShadows::shared}});
}

Status apply_flags(const Args& args, Scene& scene) {
    RenderSettings& r = scene.render;
    if (Status s = set_enum<Shading>(args, "--shading", r.shading, shading_names); !s) return s;
    // A flag overrides the whole scene, objects that choose their own shading included.
    if (args.has("--shading")) set_scene_shading(scene, r.shading);
    if (Status s = set_enum<SpecularModel>(args, "--specular", r.specular,
                                           {{"phong", SpecularModel::phong}, {"blinn", SpecularModel::blinn}});
        !s)
        return s;
    if (Status s =
            set_enum<Viewer>(args, "--viewer", r.viewer, {{"local", Viewer::local}, {"infinite", Viewer::infinite}});
        !s)
        return s;
    if (Status s = set_enum<FlatConvention>(
            args, "--flat-convention", r.flat_convention,
            {{"centroid", FlatConvention::centroid}, {"provoking", FlatConvention::provoking}});
        !s)
        return s;
    if (args.has("--two-sided")) r.two_sided = true;
    if (args.has("--no-gouraud-specular")) r.gouraud_specular = false;
    if (args.has("--srgb") && args.has("--no-srgb")) return input_error("--srgb and --no-srgb: give one of them");
    if (args.has("--srgb")) r.srgb = true;
    if (args.has("--no-srgb")) r.srgb = false;
    if (auto v = args.get("--exposure")) {
        auto e = parse_double(*v, "--exposure", -kMaxExposure, kMaxExposure);
        if (!e) return e.error();
        r.exposure = *e;
    }
    if (Status s = set_enum<ToneMap>(args, "--tone-map", r.tone_map, tone_map_names); !s) return s;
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
    if (Status s = set_enum<bool>(args, "--light-culling", r.light_culling, {{"on", true}, {"off", false}}); !s)
        return s;
    if (auto v = args.get("--light-cutoff")) {
        auto e = parse_double(*v, "--light-cutoff", 0.0, 255.0);
        if (!e) return e.error();
        r.light_cutoff = *e;
    }
    return apply_shadow_flags(args, scene);
}

// X,Y,Z: three finite numbers within the scene file's coordinate limit.
Result<dvec3> parse_vec3(const std::string& flag, const std::string& text) {
    dvec3 v;
    std::stringstream ss(text);
    std::string item;
    int n = 0;
    while (std::getline(ss, item, ',')) {
        if (n == 3) return input_error(flag + ": expected X,Y,Z (three numbers), got '" + text + "'");
        auto x = parse_double(item, flag, -1e12, 1e12);
        if (!x) return x.error();
        v[n++] = *x;
    }
    if (n != 3) return input_error(flag + ": expected X,Y,Z (three numbers), got '" + text + "'");
    return v;
}

// --camera and --eye/--target/--up/--fov. Values are checked here; how they combine with the
// file's camera (an eye at the target, say) is checked once the scene is loaded.
Result<CameraRequest> camera_request(const Args& args) {
    CameraRequest c;
    if (auto v = args.get("--camera")) {
        if (v->empty()) return input_error("--camera: expected auto, a camera index or a camera name, got ''");
        if (*v == "auto") {
            c.pick = CameraRequest::Pick::automatic;
        } else if (std::all_of(v->begin(), v->end(), [](char ch) { return ch >= '0' && ch <= '9'; })) {
            auto n = parse_int(*v, "--camera", 0, 1 << 20);
            if (!n) return n.error();
            c.pick = CameraRequest::Pick::index;
            c.index = size_t(*n);
        } else {
            c.pick = CameraRequest::Pick::name;
            c.name = *v;
        }
    }
    for (auto [flag, target] :
         {std::pair{"--eye", &c.eye}, std::pair{"--target", &c.target}, std::pair{"--up", &c.up}}) {
        if (auto v = args.get(flag)) {
            auto x = parse_vec3(flag, *v);
            if (!x) return x.error();
            *target = *x;
        }
    }
    if (c.up && glm::length(*c.up) == 0) return input_error("--up: must not be the zero vector");
    if (auto v = args.get("--fov")) {
        auto x = parse_double(*v, "--fov", 0.0, 180.0);
        if (!x) return x.error();
        if (!(*x > 0 && *x < 180)) return input_error("--fov: expected degrees in (0, 180), got '" + *v + "'");
        c.fov_y_deg = *x;
    }
    return c;
}

} // namespace

const std::vector<OptionSpec>& scene_flag_specs() {
    static const std::vector<OptionSpec> specs = {
        {"--shading", "", "MODE", "flat | gouraud | phong, for every object (overrides objects' own \"shading\")"},
        {"--specular", "", "MODEL", "phong ((R.V)^n) | blinn ((N.H)^n, as OpenGL)"},
        {"--viewer", "", "VIEWER", "local | infinite"},
        {"--two-sided", "", "", "light back faces with the flipped normal"},
        {"--flat-convention", "", "RULE", "centroid (light each polygon at its centroid) | provoking (GL_FLAT)"},
        {"--no-gouraud-specular", "", "", "Gouraud without the specular term (the lecture's textbook variant)"},
        {"--size", "", "WxH", "image size, e.g. 1024x768"},
        {"--msaa", "", "N", "1 or 4 samples per pixel"},
        {"--area-samples", "", "N", "point samples per area light (overrides the scene)"},
        {"--srgb", "", "", "encode the PNG as sRGB (colours are linear otherwise, like OpenGL)"},
        {"--no-srgb", "", "",
         "write linear colour even where the scene or a KHR-lit glTF model's default asks for sRGB"},
        {"--exposure", "", "EV", "multiply the colour by 2^EV before the tone map (default 0; scene: render.exposure)"},
        {"--tone-map", "", "OP",
         "none | khr-pbr-neutral | aces, after the exposure, before the clamp (default none; "
         "a glTF with KHR lights: khr-pbr-neutral; scene: render.tone_map)"},
        {"--light-culling", "", "on|off",
         "Phong: skip, per 32x32 tile, lights that contribute exactly 0 there "
         "(same bytes; default on)"},
        {"--light-cutoff", "", "E",
         "Phong: also skip per tile the weakest lights whose bounded contributions add "
         "up to <= E/255 (no pixel moves by more; default 0)"},
        {"--shadows", "", "", "every light casts shadows (shadow maps; default: none, the pure local model)"},
        {"--no-shadows", "", "", "no light casts, whatever the scene file says (for comparisons)"},
        {"--shadow-resolution", "", "N", "texels per side of each shadow map (cube face), 16 to 8192 (default 1024)"},
        {"--shadow-filter", "", "F", "none (hard) | pcf (3x3 texels; default) | smooth (tent over 4x4)"},
        {"--shadow-bias", "", "B", "constant depth bias in map texels at the receiver, 0 to 100 (default 1)"},
        {"--shadow-slope-bias", "", "S", "depth bias in texels x tan(angle(N, L)), 0 to 100 (default 1)"},
        {"--area-shadows", "", "MODE",
         "per-sample (each area-light sample casts; default) | shared (one cube at the light's centre)"},
        {"--compat", "", "MODE", "gl: reproduce OpenGL fixed-function (Blinn, GL defaults, clamped vertex colours)"},
        {"--camera", "", "auto|INDEX|NAME",
         "auto: frame the whole scene from the camera's view direction; INDEX or NAME: "
         "that glTF camera of the model (of a scene's first placed model)"},
        {"--eye", "", "X,Y,Z", "camera position (overrides the file's camera)"},
        {"--target", "", "X,Y,Z", "point the camera looks at"},
        {"--up", "", "X,Y,Z", "camera up vector"},
        {"--fov", "", "DEG", "vertical field of view in (0, 180); makes an orthographic camera perspective"},
    };
    return specs;
}

std::vector<OptionSpec> concat(std::vector<OptionSpec> a, const std::vector<OptionSpec>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

Result<std::vector<Shading>> parse_shading_list(const std::string& flag, const std::string& list) {
    std::vector<Shading> shadings;
    std::stringstream ss(list);
    std::string item;
    while (std::getline(ss, item, ',')) {
        const auto* named =
            std::find_if(shading_names.begin(), shading_names.end(), [&](const auto& n) { return item == n.first; });
        if (named == shading_names.end())
            return input_error(flag + ": expected flat, gouraud or phong, got '" + item + "'");
        shadings.push_back(named->second);
    }
    if (shadings.empty()) return input_error(flag + ": expected a comma-separated list");
    return shadings;
}

Status check_scene_flags(const Args& args) {
    LoadOptions load;
    if (Status s = set_enum<Compat>(args, "--compat", load.compat, {{"gl", Compat::gl}, {"none", Compat::none}}); !s)
        return s;
    if (auto c = camera_request(args); !c) return c.error();
    Scene scratch;
    return apply_flags(args, scratch);
}

namespace {

// The most a scene read from standard input may hold (a scene file's own limit, scene_json.cpp).
constexpr size_t max_stdin_bytes = size_t(64) << 20;

Result<std::string> read_stdin() {
    std::string text;
    char buffer[1 << 16];
    while (std::cin.read(buffer, sizeof buffer) || std::cin.gcount() > 0) {
        text.append(buffer, size_t(std::cin.gcount()));
        if (text.size() > max_stdin_bytes)
            return input_error("<stdin>: the scene is more than " + std::to_string(max_stdin_bytes) + " bytes");
    }
    if (std::cin.bad()) return runtime_error("<stdin>: cannot read the scene");
    return text;
}

// The digest of a file's bytes; empty when it cannot be read (the loader has read it already,
// so this only misses a file that changed in between).
std::string file_sha256(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return "";
    std::ostringstream bytes;
    bytes << in.rdbuf();
    const std::string s = bytes.str();
    return sha256_hex(s.data(), s.size());
}

} // namespace

Result<Scene> load_scene_with_flags(const std::string& path, const Args& args, bool quiet, std::string* sha256) {
    LoadOptions load;
    if (Status s = set_enum<Compat>(args, "--compat", load.compat, {{"gl", Compat::gl}, {"none", Compat::none}}); !s)
        return s.error();
    auto camera = camera_request(args);
    if (!camera) return camera.error();
    load.camera = *camera;
    std::vector<std::string> warnings;
    Result<Scene> scene = input_error("");
    if (path == "-") {
        auto text = read_stdin();
        if (!text) return text.error();
        load.model_loader = [](const std::filesystem::path& resolved, const std::string&, const ModelOptions& o) {
            return load_model(resolved, o);
        };
        std::error_code ec;
        load.warnings = &warnings;
        scene = parse_scene(*text, "<stdin>", std::filesystem::current_path(ec), load);
        if (sha256) *sha256 = sha256_hex(text->data(), text->size());
    } else {
        scene = load_scene_file(path, load, &warnings);
        if (scene && sha256) *sha256 = file_sha256(path);
    }
    if (!scene) return scene;
    if (!quiet)
        for (const std::string& w : warnings) std::fprintf(stderr, "glint: %s: warning: %s\n", path.c_str(), w.c_str());
    if (Status s = apply_flags(args, *scene); !s) return s.error();
    return scene;
}

} // namespace glint::cli
