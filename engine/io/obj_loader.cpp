// Wavefront OBJ -> Model. tinyobjloader parses (with triangulate=false, so faces keep their
// corners); every index it hands back is checked here, since it only warns about indices past
// the end of the vertex list. Material libraries are read through FolderMaterialReader, which
// opens only files inside the OBJ's folder.
#include "io/obj_loader.h"

#include "io/json_reader.h"
#include "io/obj_text_check.h"
#include "io/scene_defaults.h"

// The implementation is in Debian's shared libtinyobjloader (the float build: real_t = float,
// matching the tinyobjloader::tinyobjloader target, which defines nothing).
#include <tiny_obj_loader.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <sstream>
#include <unordered_map>

namespace glint {

namespace {

namespace fs = std::filesystem;

constexpr double max_coefficient = 1e3; // ka, kd, ks: = the scene file's limit
constexpr double max_emission = 1e6;
constexpr double max_exponent = 1e4;

struct ObjError {
    std::string what;
};

[[noreturn]] void fail(std::string what) { throw ObjError{std::move(what)}; }

// Reads `mtllib` files, but only those inside the OBJ's folder. A name that would leave it is
// remembered as a violation (the load then fails: the file is hostile or broken), a missing file
// is a warning (the geometry still loads, with the default material).
class FolderMaterialReader : public tinyobj::MaterialReader {
public:
    explicit FolderMaterialReader(fs::path folder) : folder_(std::move(folder)) {}

    bool operator()(const std::string& name, std::vector<tinyobj::material_t>* materials,
                    std::map<std::string, int>* index, std::string* warn, std::string* err) override {
        // Each name costs file-system calls (the symlink walk), so a file naming thousands is
        // refused (the fuzzers' slow input: 158 mtllib lines took 0.2 s, 3 s on a loaded machine),
        // and nothing more is looked up once the load is known to fail.
        if (!violation.empty()) return false;
        if (++names_tried_ > max_library_names) {
            violation = "more than " + std::to_string(max_library_names) + " material library names (mtllib)";
            return false;
        }
        std::string problem = model_io::uri_problem(name);
        if (!problem.empty()) {
            if (violation.empty()) violation = "mtllib " + json_io::describe(json_io::Json(name)) + ": " + problem;
            return false;
        }
        Result<fs::path> real = model_io::resolve_inside(folder_, name);
        if (!real) {
            if (real.error().message.find("symbolic link") != std::string::npos && violation.empty()) {
                violation = "mtllib " + json_io::describe(json_io::Json(name)) + ": " + real.error().message;
            } else if (warn) {
                *warn += "material library " + name + " cannot be opened (" + real.error().message + ")\n";
            }
            return false;
        }
        Result<std::string> text = model_io::read_file(*real, name);
        if (!text) {
            if (violation.empty()) violation = text.error().message;
            return false;
        }
        if (std::string bad = check_mtl_text(*text); !bad.empty()) {
            if (violation.empty()) violation = "mtllib " + name + ": " + bad;
            return false;
        }
        std::istringstream in(*text);
        tinyobj::LoadMtl(index, materials, &in, warn, err);
        libraries.push_back(name);
        return true;
    }

    std::string violation;
    std::vector<std::string> libraries;

private:
    static constexpr int max_library_names = 64;
    fs::path folder_;
    int names_tried_ = 0;
};

dvec3 color3(const tinyobj::real_t* c) { return dvec3(c[0], c[1], c[2]); }

Material material(const tinyobj::material_t& t, const std::string& path) {
    auto check = [&](dvec3 v, const char* key, double hi) {
        for (int i = 0; i < 3; ++i) {
            if (!std::isfinite(v[i]) || v[i] < 0 || v[i] > hi) {
                fail(path + "." + key + ": components must be in [0, " + json_io::format_number(hi) + "], got " +
                     json_io::format_number(v[i]));
            }
        }
        return v;
    };
    Material m;
    m.name = t.name;
    m.ka = check(color3(t.ambient), "Ka", max_coefficient);
    m.kd = check(color3(t.diffuse), "Kd", max_coefficient);
    m.ks = check(color3(t.specular), "Ks", max_coefficient);
    m.ke = check(color3(t.emission), "Ke", max_emission);
    double ns = t.shininess;
    if (!std::isfinite(ns) || ns < 0 || ns > max_exponent) {
        fail(path + ".Ns: must be in [0, 10000], got " + json_io::format_number(ns));
    }
    m.shininess = ns;
    return m;
}

bool has_texture(const tinyobj::material_t& t) {
    return !t.ambient_texname.empty() || !t.diffuse_texname.empty() || !t.specular_texname.empty() ||
           !t.specular_highlight_texname.empty() || !t.bump_texname.empty() || !t.displacement_texname.empty() ||
           !t.alpha_texname.empty() || !t.reflection_texname.empty();
}

} // namespace

Result<Model> load_obj(const std::filesystem::path& path) {
    const std::string name = path.string();
    Result<std::string> bytes = model_io::read_file(path, name);
    if (!bytes) return bytes.error();
    // What tinyobjloader would misread silently (obj_text_check.h) is refused first.
    ShortFaces short_faces;
    if (std::string problem = check_obj_text(*bytes, &short_faces); !problem.empty())
        return input_error(name + ": " + problem);
    try {
        tinyobj::attrib_t attrib;
        std::vector<tinyobj::shape_t> shapes;
        std::vector<tinyobj::material_t> mtl;
        std::string warn, err;
        FolderMaterialReader reader(path.parent_path().empty() ? fs::path(".") : path.parent_path());
        std::istringstream in(*bytes);
        bool ok = tinyobj::LoadObj(&attrib, &shapes, &mtl, &warn, &err, &in, &reader,
                                   /*triangulate=*/false, /*default_vcols_fallback=*/false);
        if (!reader.violation.empty()) return input_error(name + ": " + reader.violation);
        if (!ok) {
            std::string e = err;
            while (!e.empty() && (e.back() == '\n' || e.back() == '\r')) e.pop_back();
            std::replace(e.begin(), e.end(), '\n', ';');
            return input_error(name + ": tinyobjloader cannot load the file: " + (e.empty() ? "(no reason given)" : e));
        }

        Model model;
        const size_t nv = attrib.vertices.size() / 3;
        const size_t nn = attrib.normals.size() / 3;
        if (nv > model_io::max_vertices) {
            return input_error(name + ": " + std::to_string(nv) + " vertices, at most " +
                               std::to_string(model_io::max_vertices));
        }
        for (size_t i = 0; i < attrib.vertices.size(); ++i) {
            double v = attrib.vertices[i];
            if (!std::isfinite(v) || std::fabs(v) > model_io::max_coordinate) {
                return input_error(name + ": vertex " + std::to_string(i / 3 + 1) + " (v line " +
                                   std::to_string(i / 3 + 1) + ") has a non-finite or huge coordinate");
            }
        }
        for (size_t i = 0; i < attrib.normals.size(); ++i) {
            if (!std::isfinite(attrib.normals[i])) {
                return input_error(name + ": normal " + std::to_string(i / 3 + 1) + " (vn line) is not finite");
            }
        }
        const bool colors = !attrib.colors.empty() && attrib.colors.size() == attrib.vertices.size();

        bool textures = false;
        for (size_t i = 0; i < mtl.size(); ++i) {
            model.materials.push_back(material(mtl[i], "material \"" + mtl[i].name + "\""));
            textures |= has_texture(mtl[i]);
        }
        int default_index = -1; // the default material's, once a face needs it

        uint64_t faces = 0, corners = 0;
        size_t skipped_faces = 0, lines = 0;
        for (size_t s = 0; s < shapes.size(); ++s) {
            const tinyobj::mesh_t& sm = shapes[s].mesh;
            lines += shapes[s].lines.num_line_vertices.size() + (shapes[s].points.indices.empty() ? 0 : 1);
            const std::string shape_name = shapes[s].name.empty() ? "shape " + std::to_string(s) : shapes[s].name;

            // Face f's corners start at offsets[f]; check every index before building anything.
            std::vector<size_t> offsets(sm.num_face_vertices.size() + 1, 0);
            for (size_t f = 0; f < sm.num_face_vertices.size(); ++f)
                offsets[f + 1] = offsets[f] + sm.num_face_vertices[f];
            if (offsets.back() != sm.indices.size()) {
                return input_error(name + ": " + shape_name + ": the face list is inconsistent");
            }
            for (size_t f = 0; f < sm.num_face_vertices.size(); ++f) {
                for (size_t c = offsets[f]; c < offsets[f + 1]; ++c) {
                    const tinyobj::index_t& ix = sm.indices[c];
                    if (ix.vertex_index < 0 || size_t(ix.vertex_index) >= nv) {
                        return input_error(name + ": " + shape_name + ", face " + std::to_string(f + 1) +
                                           ": vertex index " + std::to_string(ix.vertex_index + 1) +
                                           " does not exist; the file has " + std::to_string(nv) + " vertices");
                    }
                    if (ix.normal_index >= 0 && size_t(ix.normal_index) >= nn) {
                        return input_error(name + ": " + shape_name + ", face " + std::to_string(f + 1) +
                                           ": normal index " + std::to_string(ix.normal_index + 1) +
                                           " does not exist; the file has " + std::to_string(nn) + " normals");
                    }
                    if (ix.normal_index < -1) {
                        return input_error(name + ": " + shape_name + ", face " + std::to_string(f + 1) +
                                           ": a relative normal index points before the first normal");
                    }
                }
            }

            // Group the shape's faces by material, in order of first use.
            std::vector<int> order;
            std::map<int, std::vector<size_t>> groups;
            for (size_t f = 0; f < sm.num_face_vertices.size(); ++f) {
                if (sm.num_face_vertices[f] < 3) {
                    ++skipped_faces;
                    continue;
                }
                int m = f < sm.material_ids.size() ? sm.material_ids[f] : -1;
                if (m >= int(mtl.size())) m = -1;
                if (!groups.count(m)) order.push_back(m);
                groups[m].push_back(f);
            }

            for (int m : order) {
                const std::vector<size_t>& group = groups[m];
                auto mesh = std::make_shared<Mesh>();
                bool normals = true;
                bool smooth = false;
                for (size_t f : group) {
                    for (size_t c = offsets[f]; c < offsets[f + 1]; ++c) normals &= sm.indices[c].normal_index >= 0;
                    if (f < sm.smoothing_group_ids.size() && sm.smoothing_group_ids[f] > 0) smooth = true;
                }
                // One glint vertex per distinct (position, normal) pair: a corner's own normal
                // splits a position used with several normals (a cube's corners become 3).
                std::unordered_map<uint64_t, uint32_t> vertex_of;
                for (size_t f : group) {
                    faces += 1;
                    corners += offsets[f + 1] - offsets[f];
                    if (faces > model_io::max_faces || corners > 4 * model_io::max_vertices) {
                        return input_error(name + ": more than " + std::to_string(model_io::max_faces) + " faces");
                    }
                    std::vector<uint32_t> face;
                    for (size_t c = offsets[f]; c < offsets[f + 1]; ++c) {
                        const tinyobj::index_t& ix = sm.indices[c];
                        uint64_t key = uint64_t(uint32_t(ix.vertex_index)) |
                                       (uint64_t(normals ? uint32_t(ix.normal_index) : 0u) << 32);
                        auto [it, inserted] = vertex_of.emplace(key, uint32_t(mesh->positions.size()));
                        if (inserted) {
                            size_t v = size_t(ix.vertex_index);
                            mesh->positions.push_back(
                                dvec3(attrib.vertices[3 * v], attrib.vertices[3 * v + 1], attrib.vertices[3 * v + 2]));
                            if (colors) {
                                mesh->colors.push_back(dvec3(std::max(0.0f, attrib.colors[3 * v]),
                                                             std::max(0.0f, attrib.colors[3 * v + 1]),
                                                             std::max(0.0f, attrib.colors[3 * v + 2])));
                            }
                            if (normals) {
                                size_t n = size_t(ix.normal_index);
                                dvec3 nrm(attrib.normals[3 * n], attrib.normals[3 * n + 1], attrib.normals[3 * n + 2]);
                                double len = glm::length(nrm);
                                mesh->normals.push_back(len > 1e-30 ? nrm / len : dvec3(0.0));
                            }
                        }
                        face.push_back(it->second);
                    }
                    mesh->add_face(face.data(), face.size());
                }
                if (model.objects.size() >= model_io::max_objects) {
                    return input_error(name + ": more than " + std::to_string(model_io::max_objects) +
                                       " objects (shape x material)");
                }
                uint32_t material;
                if (m >= 0) {
                    material = uint32_t(m);
                } else {
                    if (default_index < 0) {
                        default_index = int(model.materials.size());
                        model.materials.push_back(default_material(scene_defaults(Compat::none)));
                    }
                    material = uint32_t(default_index);
                }
                Object o;
                o.name = order.size() > 1 ? shape_name + "#" + (m >= 0 ? mtl[size_t(m)].name : "default") : shape_name;
                o.shape = MeshShape{mesh, path.generic_string() + "#" + shape_name};
                o.material = material;
                // Without normals, OBJ's smoothing groups decide: `s off` (the default) is flat.
                o.normals = normals ? NormalMode::automatic : smooth ? NormalMode::average : NormalMode::face;
                model.objects.push_back(std::move(o));
            }
        }

        if (textures) model.warnings.push_back("textures are ignored (glint renders material colours only)");
        // tinyobjloader drops faces of 1 or 2 corners itself (warning once per face, without a
        // line); say it once, with the count and where the first one is.
        skipped_faces += short_faces.count;
        if (skipped_faces > 0) {
            model.warnings.push_back(
                std::to_string(skipped_faces) + " faces with fewer than 3 vertices were skipped" +
                (short_faces.count ? " (the first at line " + std::to_string(short_faces.first_line) + ")" : ""));
        }
        if (lines > 0) model.warnings.push_back("lines and points (l, p) are ignored");
        std::istringstream wl(warn);
        for (std::string line; std::getline(wl, line);) {
            // tinyobjloader ends its "Degenerated face found" warning with "\n.": no line of its own.
            if (line.empty() || line == "." || line == "Degenerated face found") continue; // said above
            model.warnings.push_back("tinyobjloader: " + line);
        }
        model_io::compute_bounds(model);
        return model;
    } catch (const ObjError& e) {
        return input_error(name + ": " + e.what);
    } catch (const std::bad_alloc&) {
        return input_error(name + ": the model is too large to load");
    } catch (const std::exception& e) {
        return input_error(name + ": cannot read the model: " + e.what());
    }
}

} // namespace glint
