#include "suite/manifest.h"

#include "io/json_reader.h"
#include "io/scene_file.h"
#include "scene/shading_names.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace glint {

using namespace json_io;
namespace fs = std::filesystem;

namespace {

// Limits, as the scene loader's: far above a sensible suite, low enough that a hostile or
// mistyped manifest cannot exhaust memory.
constexpr int max_nesting = 16;
constexpr size_t max_file_bytes = size_t(16) << 20;
constexpr size_t max_cases = 100000;
constexpr int max_image_size = 16384;

// Policy keys are glint diff's flag names without the dashes; present keys override `base`.
DiffPolicy read_policy(const Json& j, const std::string& path, DiffPolicy base) {
    ObjectReader r(j, path, "a policy");
    constexpr double big = 1e30;
    if (auto v = r.number("fail", Range{0, big})) base.fail.threshold = *v;
    if (auto v = r.number("fail_percent", Range{0, 100})) base.fail.percent = *v;
    if (auto v = r.number("hard_fail", Range{0, big})) base.fail.hard = *v;
    if (auto v = r.number("allow_failures", Range{0, 1e15})) {
        if (*v != std::floor(*v))
            fail(r.path_of("allow_failures"), "must be a whole number, got " + describe(*r.get("allow_failures")));
        base.fail.allowed_pixels = uint64_t(*v);
    }
    const bool warn = r.has("warn") || r.has("warn_percent") || r.has("hard_warn");
    if (warn && !base.warn_enabled) {
        base.warn_enabled = true;
        base.warn.threshold = base.fail.threshold; // the unset warn values default as in glint diff
    }
    if (auto v = r.number("warn", Range{0, big})) base.warn.threshold = *v;
    if (auto v = r.number("warn_percent", Range{0, 100})) base.warn.percent = *v;
    if (auto v = r.number("hard_warn", Range{0, big})) base.warn.hard = *v;
    r.finish();
    return base;
}

bool glob_match(std::string_view pattern, std::string_view name) {
    if (pattern.empty()) return name.empty();
    if (pattern[0] == '*') {
        for (size_t i = 0; i <= name.size(); ++i)
            if (glob_match(pattern.substr(1), name.substr(i))) return true;
        return false;
    }
    if (name.empty()) return false;
    return (pattern[0] == '?' || pattern[0] == name[0]) && glob_match(pattern.substr(1), name.substr(1));
}

// The scene files an entry names: itself, or the regular files its glob matches, sorted.
std::vector<fs::path> expand_scene(const fs::path& base, const std::string& text, const std::string& path) {
    if (text.empty()) fail(path, "must name a scene file, got \"\"");
    if (fs::path(text).is_absolute())
        fail(path, "must be relative to the manifest's folder, got " + describe(Json(text)));
    const fs::path full = (base / text).lexically_normal();
    const std::string file = full.filename().string();
    const std::string folder = full.parent_path().string();
    if (folder.find_first_of("*?") != std::string::npos)
        fail(path, "a glob may use * and ? in the file name only, got " + describe(Json(text)));
    if (file.find_first_of("*?") == std::string::npos) return {full};
    std::vector<fs::path> out;
    std::error_code ec;
    for (auto it = fs::directory_iterator(full.parent_path(), ec); !ec && it != fs::directory_iterator();
         it.increment(ec))
        if (it->is_regular_file(ec) && glob_match(file, it->path().filename().string()))
            out.push_back(it->path().lexically_normal());
    std::sort(out.begin(), out.end());
    if (out.empty())
        fail(path, "the glob " + describe(Json(text)) + " matches no file in " + full.parent_path().string());
    return out;
}

std::string substitute(std::string text, const std::map<std::string, std::string>& vars, const std::string& path) {
    std::string out;
    for (size_t i = 0; i < text.size(); ++i) {
        if (text[i] != '{') {
            out += text[i];
            continue;
        }
        const size_t close = text.find('}', i);
        if (close == std::string::npos) fail(path, "unclosed { in " + describe(Json(text)));
        const std::string key = text.substr(i + 1, close - i - 1);
        auto it = vars.find(key);
        if (it == vars.end())
            fail(path, "unknown placeholder {" + key + "} in " + describe(Json(text)) +
                           "; known: {scene}, {shading}, {name}");
        out += it->second;
        i = close;
    }
    return out;
}

RenderOverrides read_overrides(ObjectReader& r) {
    RenderOverrides o;
    o.width = r.integer("width", 1, max_image_size);
    o.height = r.integer("height", 1, max_image_size);
    if (auto m = r.integer("msaa", 1, 4)) {
        if (*m != 1 && *m != 4) fail(r.path_of("msaa"), "must be 1 or 4, got " + std::to_string(*m));
        o.msaa = m;
    }
    o.area_samples = r.integer("area_samples", 1, 4096);
    o.specular =
        r.enumeration<SpecularModel>("specular", {{"phong", SpecularModel::phong}, {"blinn", SpecularModel::blinn}});
    o.viewer = r.enumeration<Viewer>("viewer", {{"local", Viewer::local}, {"infinite", Viewer::infinite}});
    o.flat_convention = r.enumeration<FlatConvention>(
        "flat_convention", {{"centroid", FlatConvention::centroid}, {"provoking", FlatConvention::provoking}});
    o.two_sided = r.boolean("two_sided");
    o.gouraud_specular = r.boolean("gouraud_specular");
    o.srgb = r.boolean("srgb");
    o.compat = r.enumeration<Compat>("compat", {{"none", Compat::none}, {"gl", Compat::gl}});
    return o;
}

Suite parse_suite(const Json& root, const fs::path& manifest) {
    Suite suite;
    suite.manifest = manifest;
    const fs::path base = manifest.parent_path();
    ObjectReader r(root, "", "a suite");
    suite.name = r.string("name").value_or(manifest.stem().string());
    if (const Json* p = r.get("policy")) suite.policy = read_policy(*p, "policy", suite.policy);
    const Json& cases = r.require("cases", "a suite lists its cases");
    if (!cases.is_array() || cases.empty()) fail("cases", "expected a non-empty array, got " + describe(cases));
    std::map<std::string, std::string> names; // case name -> where it was made
    for (size_t i = 0; i < cases.size(); ++i) {
        const std::string path = index_path("cases", i);
        ObjectReader c(cases[i], path, "a case");
        const std::string scene_text =
            read_string(c.require("scene", "each case names a scene file or glob"), c.path_of("scene"));
        const std::string golden =
            read_string(c.require("golden", "each case names its golden image"), c.path_of("golden"));
        const std::optional<std::string> name_template = c.string("name");
        std::vector<std::optional<Shading>> shadings{std::nullopt};
        bool expanded = false;
        if (const Json* s = c.get("shading")) {
            if (s->is_array()) {
                if (s->empty()) fail(c.path_of("shading"), "expected one mode or a non-empty array of modes");
                shadings.clear();
                std::set<int> seen;
                for (size_t k = 0; k < s->size(); ++k) {
                    Shading m = read_enum<Shading>((*s)[k], index_path(c.path_of("shading"), k), shading_names);
                    if (!seen.insert(int(m)).second)
                        fail(index_path(c.path_of("shading"), k), "the mode " + describe((*s)[k]) + " is listed twice");
                    shadings.push_back(m);
                }
                expanded = true;
            } else {
                shadings = {read_enum<Shading>(*s, c.path_of("shading"), shading_names)};
            }
        }
        RenderOverrides overrides = read_overrides(c);
        DiffPolicy policy = suite.policy;
        if (const Json* p = c.get("policy")) policy = read_policy(*p, c.path_of("policy"), policy);
        c.finish();
        if (golden.empty() || fs::path(golden).is_absolute())
            fail(c.path_of("golden"), "must be a relative .png path, got " + describe(Json(golden)));
        for (const fs::path& scene : expand_scene(base, scene_text, c.path_of("scene"))) {
            for (const std::optional<Shading>& shading : shadings) {
                std::map<std::string, std::string> vars = {{"scene", scene.stem().string()}};
                if (shading) vars["shading"] = shading_name(*shading);
                SuiteCase sc;
                sc.index = suite.cases.size();
                sc.json_path = path;
                sc.scene = scene;
                sc.overrides = overrides;
                if (shading) sc.overrides.shading = shading;
                sc.policy = policy;
                sc.name = name_template
                              ? substitute(*name_template, vars, c.path_of("name"))
                              : scene.stem().string() + (expanded ? std::string(".") + shading_name(*shading) : "");
                if (sc.name.empty() || sc.name.find_first_of("/\\") != std::string::npos || sc.name[0] == '.')
                    fail(c.path_of("name"), "a case name must be a plain file name, got " + describe(Json(sc.name)));
                vars["name"] = sc.name;
                const std::string golden_rel = substitute(golden, vars, c.path_of("golden"));
                if (fs::path(golden_rel).extension() != ".png")
                    fail(c.path_of("golden"), "must end in .png, got " + describe(Json(golden_rel)));
                sc.golden = (base / golden_rel).lexically_normal();
                if (auto [it, fresh] = names.emplace(sc.name, path); !fresh)
                    fail(path, "makes the case " + describe(Json(sc.name)) + " again (first made by " + it->second +
                                   "); give the entry a \"name\" template such as \"{scene}.{shading}\"");
                if (suite.cases.size() >= max_cases) fail(path, "at most " + std::to_string(max_cases) + " cases");
                suite.cases.push_back(std::move(sc));
            }
        }
    }
    r.finish();
    return suite;
}

} // namespace

Result<Suite> load_suite(const fs::path& manifest) {
    const std::string name = manifest.string();
    std::error_code ec;
    const fs::file_status status = fs::status(manifest, ec);
    if (ec || !fs::exists(status)) return input_error(name + ": cannot open the suite manifest: no such file");
    if (!fs::is_regular_file(status)) return input_error(name + ": cannot open the suite manifest: not a regular file");
    const uintmax_t size = fs::file_size(manifest, ec);
    if (!ec && size > max_file_bytes)
        return input_error(name + ": the manifest is " + std::to_string(size) + " bytes, at most " +
                           std::to_string(max_file_bytes));
    std::ifstream in(manifest, std::ios::binary);
    if (!in) return input_error(name + ": cannot open the suite manifest");
    std::ostringstream text;
    text << in.rdbuf();
    try {
        return parse_suite(parse_json(text.str(), max_nesting), manifest);
    } catch (const FieldError& e) {
        std::string where = name;
        if (e.line > 0) where += ":" + std::to_string(e.line) + ":" + std::to_string(e.column);
        return input_error(where + ": " + (e.path.empty() ? "" : e.path + ": ") + e.what);
    } catch (const std::bad_alloc&) {
        return input_error(name + ": the manifest is too large to load");
    } catch (const nlohmann::json::exception& e) {
        return input_error(name + ": cannot read the manifest: " + e.what());
    }
}

void apply_overrides(const RenderOverrides& o, Scene& scene) {
    RenderSettings& r = scene.render;
    if (o.width && o.height) {
        r.width = *o.width;
        r.height = *o.height;
    } else if (o.width || o.height) {
        // One side given: the other follows the scene's aspect (as tests/golden_test.cpp sizes goldens).
        const double aspect = double(r.width) / double(r.height);
        r.width = o.width ? *o.width : std::max(1, int(std::lround(*o.height * aspect)));
        r.height = o.height ? *o.height : std::max(1, int(std::lround(*o.width / aspect)));
    }
    if (o.shading) set_scene_shading(scene, *o.shading);
    if (o.msaa) r.msaa = *o.msaa;
    if (o.area_samples) r.area_samples = *o.area_samples;
    if (o.specular) r.specular = *o.specular;
    if (o.viewer) r.viewer = *o.viewer;
    if (o.flat_convention) r.flat_convention = *o.flat_convention;
    if (o.two_sided) r.two_sided = *o.two_sided;
    if (o.gouraud_specular) r.gouraud_specular = *o.gouraud_specular;
    if (o.srgb) r.srgb = *o.srgb;
}

Result<std::vector<Scene>> load_case_scenes(const Suite& suite) {
    std::map<std::pair<fs::path, int>, Scene> loaded;
    std::vector<Scene> scenes;
    scenes.reserve(suite.cases.size());
    for (const SuiteCase& c : suite.cases) {
        const Compat compat = c.overrides.compat.value_or(Compat::none);
        auto key = std::pair{c.scene, int(compat)};
        auto it = loaded.find(key);
        if (it == loaded.end()) {
            LoadOptions load;
            load.compat = compat;
            Result<Scene> scene = load_scene_file(c.scene, load);
            if (!scene)
                return input_error(suite.manifest.string() + ": " + c.json_path + " (case " + c.name +
                                   "): " + scene.error().message);
            it = loaded.emplace(key, std::move(*scene)).first;
        }
        scenes.push_back(it->second);
        apply_overrides(c.overrides, scenes.back());
    }
    return scenes;
}

} // namespace glint
