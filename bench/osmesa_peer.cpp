// glint_osmesa_peer: the same scene drawn the way OpenGL programs draw it on Mesa's llvmpipe
// through OSMesa: flat and Gouraud with the lecture's own pipeline, OpenGL 1.x fixed-function
// lighting (glLight/glMaterial, Blinn specular as GL does), and `--shading phong` with an OpenGL 2
// program that lights per pixel (GLSL 1.20, bench/gl2_lighting.h). It is the peer glint is
// measured against, so it should be a good GL program, not a strawman: geometry is uploaded once
// into buffer objects (GL 1.5); a frame is state + draws + glFinish, and the image is read from
// the buffer OSMesa renders into (no glReadPixels copy, which a GL program on OSMesa would not
// make); glibc is told to keep Mesa's per-draw buffers mapped (glint/heap.h), as glint is.
//
//   glint_osmesa_peer SCENE.json --shading flat|gouraud|phong --size WxH --frames N [--out OUT.png]
//   glint_osmesa_peer SCENE.json --shading gouraud --size WxH --once --out OUT.png
//   glint_osmesa_peer SCENE.json --compat-check
//
// Geometry and lights come from glint itself (load_scene with Compat::gl, build_world,
// punctual_lights), so the two programs cannot disagree about tessellation, normals or area-light
// samples; only the lighting and rasterisation are GL's. What GL cannot express is listed by
// --compat-check (exit 1 when anything differs) and warned about when rendering.
//
// More lights than GL_MAX_LIGHTS (8 on Mesa): a fixed-function program draws the scene again per
// group of 8 lights and adds the passes with blending (glBlendFunc(GL_ONE, GL_ONE), depth test
// GL_EQUAL, no depth writes); the global ambient and emission are only in the first pass. The
// sum matches one pass up to 8-bit rounding per pass, except in Gouraud where a vertex's summed
// colour exceeds 1: one pass clamps the sum at the vertex and then interpolates, passes clamp
// each part and the sum is clamped per pixel after interpolation, so the passes are brighter
// between such a vertex and its neighbours. (Flat is exact: the clamped sum of clamped parts is
// the clamped sum.)
#include "bench_common.h"
#include "gl2_lighting.h"

#include "io/image_io.h"
#include "model/punctual.h"
#include "scene/camera.h"
#include "scene/world.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <glint/heap.h>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <string>
#include <vector>

namespace {

const char* kProgram = "glint_osmesa_peer";

// GL's limit for GL_SHININESS and GL_SPOT_EXPONENT (larger values are GL_INVALID_VALUE).
constexpr double kGlMaxExponent = 128.0;
// GL_MAX_LIGHTS is at least 8 and is 8 on Mesa; --compat-check runs without a context.
constexpr size_t kGlMinMaxLights = 8;

// Everything in the scene that this GL program cannot draw the way glint's --compat gl does.
std::vector<std::string> compat_differences(const glint::Scene& s, const glint::WorldMesh& w, size_t punctual_count) {
    std::vector<std::string> d;
    const glint::RenderSettings& r = s.render;
    bool fixed_function = r.shading != glint::Shading::phong;
    if (r.shading == glint::Shading::gouraud && punctual_count > kGlMinMaxLights)
        d.push_back(std::to_string(punctual_count) +
                    " lights > GL_MAX_LIGHTS: drawn in additive passes, which "
                    "clamp vertex colours per pass (brighter where a vertex's sum exceeds 1)");
    if (fixed_function && r.specular != glint::SpecularModel::blinn)
        d.push_back("specular phong: GL fixed-function has only Blinn (N.H)^n");
    if (r.shading == glint::Shading::flat && r.flat_convention != glint::FlatConvention::provoking)
        d.push_back("flat_convention centroid: GL_FLAT takes the provoking (last) vertex's colour");
    if (r.shading == glint::Shading::gouraud && !r.clamp_vertex_colors)
        d.push_back("clamp_vertex_colors false: GL clamps vertex colours before interpolation");
    if (r.srgb) d.push_back("srgb: the peer writes linear colours");
    for (size_t i = 0; i < s.lights.size(); ++i) {
        const glint::Light& l = s.lights[i];
        std::string at = "lights[" + std::to_string(i) + "]";
        if (fixed_function && l.range > 0 && l.type != glint::LightType::directional)
            d.push_back(at + ".range: GL fixed-function has no range window");
        if (fixed_function && l.type == glint::LightType::spot && l.spot_form == glint::SpotForm::smooth)
            d.push_back(at + ": smooth spot cone: GL fixed-function has only cutoff/exponent");
        if (fixed_function && l.type == glint::LightType::spot && l.spot_form == glint::SpotForm::gl &&
            l.exponent > kGlMaxExponent)
            d.push_back(at + ".exponent > 128: GL's limit (clamped)");
    }
    for (const glint::Material& m : s.materials)
        if (fixed_function && m.shininess > kGlMaxExponent)
            d.push_back("materials." + m.name + ".shininess > 128: GL's limit (clamped)");
    for (const glint::dvec3& t : w.tints)
        if (t != glint::dvec3(1.0)) {
            d.push_back("vertex colours: not drawn (GL_COLOR_MATERIAL cannot multiply both ka and kd)");
            break;
        }
    return d;
}

void light_fv(GLenum light, GLenum pname, glint::dvec3 v, float w) {
    const float f[4] = {float(v.x), float(v.y), float(v.z), w};
    glLightfv(light, pname, f);
}

void material_fv(GLenum pname, glint::dvec3 v) {
    const float f[4] = {float(v.x), float(v.y), float(v.z), 1.0f};
    glMaterialfv(GL_FRONT_AND_BACK, pname, f);
}

// A run of triangles with one material, as a range of the index buffer.
struct DrawRange {
    uint32_t material = 0;
    size_t first = 0; // index, not byte offset
    size_t count = 0;
};

struct Peer {
    const glint::Scene* scene = nullptr;
    GLuint program = 0; // the GL 2 per-pixel program (--shading phong), else 0
    std::vector<glint::PunctualLight> lights;
    std::vector<DrawRange> ranges;
    int max_lights = 8;
    int passes = 1;
    glint::dmat4 view{1.0};
    glint::dmat4 proj{1.0};
};

// Uploads the world mesh into buffer objects, grouped by material; triangle vertex order is kept,
// so the provoking (last) vertex of each triangle is the one glint's provoking convention uses.
void upload(const glint::WorldMesh& w, Peer& p) {
    std::vector<float> vertices;
    vertices.reserve(w.positions.size() * 6);
    for (size_t i = 0; i < w.positions.size(); ++i) {
        for (int k = 0; k < 3; ++k) vertices.push_back(float(w.positions[i][k]));
        for (int k = 0; k < 3; ++k) vertices.push_back(float(w.normals[i][k]));
    }
    std::vector<uint32_t> indices;
    indices.reserve(w.triangles.size());
    for (uint32_t m = 0; m < p.scene->materials.size(); ++m) {
        DrawRange r{m, indices.size(), 0};
        for (size_t t = 0; t < w.triangle_count(); ++t) {
            if (w.face_materials[w.triangle_faces[t]] != m) continue;
            indices.insert(indices.end(), &w.triangles[3 * t], &w.triangles[3 * t] + 3);
        }
        r.count = indices.size() - r.first;
        if (r.count) p.ranges.push_back(r);
    }
    GLuint buffers[2];
    glGenBuffers(2, buffers);
    glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices.size() * sizeof(float)), vertices.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(indices.size() * sizeof(uint32_t)), indices.data(),
                 GL_STATIC_DRAW);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 6 * sizeof(float), nullptr);
    glNormalPointer(GL_FLOAT, 6 * sizeof(float), reinterpret_cast<const void*>(3 * sizeof(float)));
}

// State that does not change between frames.
void setup_state(Peer& p) {
    const glint::Scene& s = *p.scene;
    glViewport(0, 0, s.render.width, s.render.height);
    glEnable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE); // glint draws back faces too
    glDisable(GL_NORMALIZE); // world-space normals are unit and the view matrix is rigid
    glEnable(GL_LIGHTING);
    glShadeModel(s.render.shading == glint::Shading::flat ? GL_FLAT : GL_SMOOTH);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, s.render.viewer == glint::Viewer::local ? GL_TRUE : GL_FALSE);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, s.render.two_sided ? GL_TRUE : GL_FALSE);
    glClearColor(float(s.render.background.x), float(s.render.background.y), float(s.render.background.z), 1.0f);
    glClearDepth(1.0);

    double aspect = double(s.render.width) / double(s.render.height);
    // glint's projection_matrix is Vulkan's (y down, depth [0,1]); GL wants y up and depth [-1,1].
    p.proj = glm::perspectiveRH_NO(s.camera.fov_y_deg * std::numbers::pi / 180.0, aspect, s.camera.near_plane,
                                   s.camera.far_plane);
    p.view = glint::view_matrix(s.camera);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixd(glm::value_ptr(p.proj));
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixd(glm::value_ptr(p.view)); // the world mesh is in world space: model = identity
}

// Lights [first, first + max_lights) as GL_LIGHT0.. Called with the view matrix on the modelview
// stack, so GL stores positions and spot directions in eye space, as the lighting needs.
void set_lights(const Peer& p, size_t first) {
    for (int i = 0; i < p.max_lights; ++i) {
        GLenum L = GLenum(GL_LIGHT0 + i);
        size_t li = first + size_t(i);
        if (li >= p.lights.size()) {
            glDisable(L);
            continue;
        }
        const glint::PunctualLight& l = p.lights[li];
        glEnable(L);
        if (l.kind == glint::PunctualKind::directional)
            light_fv(L, GL_POSITION, -l.direction, 0.0f); // GL: the direction toward the light
        else
            light_fv(L, GL_POSITION, l.position, 1.0f);
        light_fv(L, GL_AMBIENT, l.ambient, 1.0f);
        light_fv(L, GL_DIFFUSE, l.diffuse, 1.0f);
        light_fv(L, GL_SPECULAR, l.specular, 1.0f);
        glLightf(L, GL_CONSTANT_ATTENUATION, float(l.attenuation.x));
        glLightf(L, GL_LINEAR_ATTENUATION, float(l.attenuation.y));
        glLightf(L, GL_QUADRATIC_ATTENUATION, float(l.attenuation.z));
        if (l.kind == glint::PunctualKind::spot && l.cos_cutoff >= -1.5) {
            light_fv(L, GL_SPOT_DIRECTION, l.direction, 0.0f);
            double cutoff = std::acos(std::clamp(l.cos_cutoff, -1.0, 1.0)) * 180.0 / std::numbers::pi;
            glLightf(L, GL_SPOT_CUTOFF, float(std::min(cutoff, 90.0)));
            glLightf(L, GL_SPOT_EXPONENT, float(std::min(l.exponent, kGlMaxExponent)));
        } else {
            glLightf(L, GL_SPOT_CUTOFF, 180.0f);
            glLightf(L, GL_SPOT_EXPONENT, 0.0f);
        }
    }
}

GLuint compile(GLenum stage, const std::string& source) {
    GLuint sh = glCreateShader(stage);
    const char* text = source.c_str();
    glShaderSource(sh, 1, &text, nullptr);
    glCompileShader(sh);
    GLint ok = 0;
    glGetShaderiv(sh, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[4096];
        glGetShaderInfoLog(sh, sizeof log, nullptr, log);
        std::fprintf(stderr, "%s: GLSL compile failed:\n%s\n%s\n", kProgram, log, source.c_str());
        std::exit(1);
    }
    return sh;
}

// Builds the per-pixel program and sets the uniforms that do not depend on the material.
void setup_program(Peer& p) {
    const glint::Scene& s = *p.scene;
    GLuint prog = glCreateProgram();
    glAttachShader(prog, compile(GL_VERTEX_SHADER, bench::gl2_vertex_source()));
    glAttachShader(prog, compile(GL_FRAGMENT_SHADER, bench::gl2_fragment_source(p.lights, s.render)));
    glLinkProgram(prog);
    GLint ok = 0;
    glGetProgramiv(prog, GL_LINK_STATUS, &ok);
    if (!ok) {
        std::fprintf(stderr, "%s: GLSL link failed\n", kProgram);
        std::exit(1);
    }
    glUseProgram(prog);
    p.program = prog;
    auto u3 = [&](const char* name, glint::dvec3 v) {
        glUniform3f(glGetUniformLocation(prog, name), float(v.x), float(v.y), float(v.z));
    };
    u3("u_eye", s.camera.eye);
    u3("u_view_dir", glint::infinite_view_dir(s.camera));
    for (size_t i = 0; i < p.lights.size(); ++i) {
        const glint::PunctualLight& l = p.lights[i];
        std::string k = "[" + std::to_string(i) + "]";
        u3(("u_pos" + k).c_str(), l.kind == glint::PunctualKind::directional ? l.direction : l.position);
        u3(("u_att" + k).c_str(), l.attenuation);
        glUniform4f(glGetUniformLocation(prog, ("u_spot" + k).c_str()), float(l.direction.x), float(l.direction.y),
                    float(l.direction.z), float(l.cos_cutoff));
        glUniform1f(glGetUniformLocation(prog, ("u_spot_exp" + k).c_str()), float(l.exponent));
        glUniform1f(glGetUniformLocation(prog, ("u_range" + k).c_str()), float(l.range));
        glUniform2f(glGetUniformLocation(prog, ("u_smooth" + k).c_str()), float(l.smooth_scale),
                    float(l.smooth_offset));
    }
}

// Per material: what GL's gl_FrontLightProduct and sceneColor hold.
void set_material_uniforms(const Peer& p, const glint::Material& m) {
    const glint::Scene& s = *p.scene;
    auto u3 = [&](const std::string& name, glint::dvec3 v) {
        glUniform3f(glGetUniformLocation(p.program, name.c_str()), float(v.x), float(v.y), float(v.z));
    };
    u3("u_scene_color", m.ke + m.ka * s.global_ambient);
    glUniform1f(glGetUniformLocation(p.program, "u_shininess"), float(m.shininess));
    for (size_t i = 0; i < p.lights.size(); ++i) {
        const glint::PunctualLight& l = p.lights[i];
        std::string k = "[" + std::to_string(i) + "]";
        u3("u_amb" + k, m.ka * l.ambient);
        u3("u_dif" + k, m.kd * l.diffuse);
        u3("u_spec" + k, m.ks * l.specular);
    }
}

void draw_frame(const Peer& p) {
    const glint::Scene& s = *p.scene;
    if (p.program) {
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        for (const DrawRange& r : p.ranges) {
            set_material_uniforms(p, s.materials[r.material]);
            glDrawElements(GL_TRIANGLES, GLsizei(r.count), GL_UNSIGNED_INT,
                           reinterpret_cast<const void*>(r.first * sizeof(uint32_t)));
        }
        return;
    }
    bool drop_specular = s.render.shading == glint::Shading::gouraud && !s.render.gouraud_specular;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (int pass = 0; pass < p.passes; ++pass) {
        bool first = pass == 0;
        if (first) {
            glDisable(GL_BLEND);
            glDepthFunc(GL_LESS); // glint's depth test
            glDepthMask(GL_TRUE);
        } else {
            glEnable(GL_BLEND);
            glBlendFunc(GL_ONE, GL_ONE);
            glDepthFunc(GL_EQUAL); // same vertices, same transform: the same depths (GL invariance)
            glDepthMask(GL_FALSE);
        }
        glint::dvec3 ambient = first ? s.global_ambient : glint::dvec3(0.0);
        const float model_ambient[4] = {float(ambient.x), float(ambient.y), float(ambient.z), 1.0f};
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, model_ambient);
        set_lights(p, size_t(pass) * size_t(p.max_lights));
        for (const DrawRange& r : p.ranges) {
            const glint::Material& m = s.materials[r.material];
            material_fv(GL_AMBIENT, m.ka);
            material_fv(GL_DIFFUSE, m.kd);
            material_fv(GL_SPECULAR, drop_specular ? glint::dvec3(0.0) : m.ks);
            material_fv(GL_EMISSION, first ? m.ke : glint::dvec3(0.0));
            glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, float(std::min(m.shininess, kGlMaxExponent)));
            glDrawElements(GL_TRIANGLES, GLsizei(r.count), GL_UNSIGNED_INT,
                           reinterpret_cast<const void*>(r.first * sizeof(uint32_t)));
        }
    }
}

// glFinish: the time of a frame includes all of the rendering, as glint's draw waits for its
// fence, and OSMesa has then written the frame into the buffer it was given (GL order: bottom
// row first), which is where a GL program on OSMesa reads its image.
void finish_frame() { glFinish(); }

// GL's origin is the bottom-left corner; glint's images are top row first.
glint::Image8 to_image(const glint::Scene& s, const std::vector<uint8_t>& pixels) {
    glint::Image8 img(s.render.width, s.render.height);
    size_t row = size_t(s.render.width) * 4;
    for (int y = 0; y < s.render.height; ++y)
        std::memcpy(img.at(0, y), &pixels[size_t(s.render.height - 1 - y) * row], row);
    return img;
}

} // namespace

int main(int argc, char** argv) {
    auto t_start = bench::Clock::now();
    if (!bench::default_heap())
        glint::keep_heap_resident(); // Mesa's per-draw vertex buffers stay mapped between frames
    bench::Args args = bench::parse_args(argc, argv);
    glint::Scene scene = bench::load_scene_or_exit(kProgram, args);
    glint::WorldMesh world = glint::build_world(scene);
    Peer p;
    p.scene = &scene;
    p.lights = glint::punctual_lights(scene.lights, scene.render.area_samples);
    auto t_loaded = bench::Clock::now();

    std::vector<std::string> diffs = compat_differences(scene, world, p.lights.size());
    if (args.compat_check) {
        for (const std::string& d : diffs) std::printf("%s: %s: %s\n", kProgram, args.scene.c_str(), d.c_str());
        if (diffs.empty())
            std::printf("%s: %s: GL fixed-function draws this scene as glint --compat gl does\n", kProgram,
                        args.scene.c_str());
        return diffs.empty() ? 0 : 1;
    }
    for (const std::string& d : diffs) std::fprintf(stderr, "%s: warning: %s\n", kProgram, d.c_str());

    // OSMesa renders into memory we own; it must outlive the context's use of it.
    std::vector<uint8_t> osmesa_buffer(size_t(scene.render.width) * size_t(scene.render.height) * 4);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    if (!ctx) {
        std::fprintf(stderr, "%s: OSMesaCreateContextExt failed\n", kProgram);
        return 1;
    }
    if (!OSMesaMakeCurrent(ctx, osmesa_buffer.data(), GL_UNSIGNED_BYTE, scene.render.width, scene.render.height)) {
        std::fprintf(stderr, "%s: OSMesaMakeCurrent failed (%dx%d)\n", kProgram, scene.render.width,
                     scene.render.height);
        OSMesaDestroyContext(ctx);
        return 1;
    }
    auto t_context = bench::Clock::now();

    glGetIntegerv(GL_MAX_LIGHTS, &p.max_lights);
    p.max_lights = std::max(p.max_lights, 1);
    p.passes = std::max<int>(1, int((p.lights.size() + size_t(p.max_lights) - 1) / size_t(p.max_lights)));
    setup_state(p);
    if (scene.render.shading == glint::Shading::phong) {
        glDisable(GL_LIGHTING);
        p.passes = 1;
        setup_program(p);
    }
    upload(world, p);
    auto t_prepared = bench::Clock::now();

    draw_frame(p);
    finish_frame();
    auto t_first = bench::Clock::now();
    if (GLenum e = glGetError(); e != GL_NO_ERROR) {
        std::fprintf(stderr, "%s: GL error 0x%04x\n", kProgram, e);
        OSMesaDestroyContext(ctx);
        return 1;
    }

    bench::FrameReport rep;
    rep.program = kProgram;
    rep.device = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    rep.passes = p.passes;
    rep.lights = unsigned(p.lights.size());
    rep.triangles = unsigned(world.triangle_count());
    rep.load_ms = bench::ms_between(t_start, t_loaded);
    rep.context_ms = bench::ms_between(t_loaded, t_context);
    rep.prepare_ms = bench::ms_between(t_context, t_prepared);
    rep.first_frame_ms = bench::ms_between(t_prepared, t_first);
    if (!args.once) {
        rep.frame_ms.reserve(size_t(args.frames));
        double cpu0 = bench::process_cpu_ms();
        for (int i = 0; i < args.frames; ++i) {
            auto t0 = bench::Clock::now();
            draw_frame(p);
            finish_frame();
            rep.frame_ms.push_back(bench::ms_between(t0, bench::Clock::now()));
        }
        rep.cpu_ms_per_frame = (bench::process_cpu_ms() - cpu0) / args.frames;
    }
    int code = 0;
    if (!args.out.empty()) {
        if (glint::Status st = glint::write_png(args.out, to_image(scene, osmesa_buffer)); !st) {
            std::fprintf(stderr, "%s: %s\n", kProgram, st.error().message.c_str());
            code = 1;
        }
    }
    if (!args.once) bench::print_frame_json(args, rep);
    OSMesaDestroyContext(ctx);
    return code;
}
