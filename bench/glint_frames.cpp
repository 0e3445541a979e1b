// glint_frames: glint's side of the peer comparison (issue 6), measured exactly as
// glint_osmesa_peer measures GL: the same command line, the same scene loading (Compat::gl,
// msaa 1), one untimed first frame, then N warm frames, each one Renderer::draw8() (record,
// submit, wait, readback into an Image8), and the same JSON line.
//
//   glint_frames SCENE.json --shading flat|gouraud|phong --size WxH --frames N [--out OUT.png]
#include "bench_common.h"

#include "io/image_io.h"

#include <glint/heap.h>
#include <glint/renderer.h>

#include <cstdio>

namespace {

const char* kProgram = "glint_frames";

int fail(const glint::Error& e) {
    std::fprintf(stderr, "%s: %s\n", kProgram, e.message.c_str());
    return e.kind == glint::ErrorKind::input ? 2 : 1;
}

} // namespace

int main(int argc, char** argv) {
    auto t_start = bench::Clock::now();
    if (!bench::default_heap())
        glint::keep_heap_resident(); // as the glint CLI does, and as the peer does for Mesa's buffers
    bench::Args args = bench::parse_args(argc, argv);
    if (args.once || args.compat_check)
        bench::usage_error(kProgram, "--once and --compat-check are the peer's; "
                                     "time `glint render` for start-to-PNG");
    glint::Scene scene = bench::load_scene_or_exit(kProgram, args);
    auto t_loaded = bench::Clock::now();

    auto created = glint::Renderer::create({});
    if (!created) return fail(created.error());
    glint::Renderer& r = *created.value();
    auto t_context = bench::Clock::now();

    if (glint::Status st = r.prepare(scene, glint::Renderer::Target::rgba8); !st) return fail(st.error());
    auto t_prepared = bench::Clock::now();
    auto image = r.draw8(); // the first draw pays lavapipe's shader JIT
    if (!image) return fail(image.error());
    auto t_first = bench::Clock::now();

    bench::FrameReport rep;
    rep.program = kProgram;
    rep.device = r.device().name;
    rep.lights = r.stats().lights;
    rep.triangles = r.stats().triangles;
    // glint's load_ms is the scene file only; its world mesh is built inside prepare().
    rep.load_ms = bench::ms_between(t_start, t_loaded);
    rep.context_ms = bench::ms_between(t_loaded, t_context);
    rep.prepare_ms = bench::ms_between(t_context, t_prepared);
    rep.first_frame_ms = bench::ms_between(t_prepared, t_first);
    rep.frame_ms.reserve(size_t(args.frames));
    double cpu0 = bench::process_cpu_ms();
    for (int i = 0; i < args.frames; ++i) {
        auto t0 = bench::Clock::now();
        image = r.draw8();
        rep.frame_ms.push_back(bench::ms_between(t0, bench::Clock::now()));
        if (!image) return fail(image.error());
    }
    rep.cpu_ms_per_frame = (bench::process_cpu_ms() - cpu0) / args.frames;
    if (!args.out.empty())
        if (glint::Status st = glint::write_png(args.out, *image); !st) return fail(st.error());
    bench::print_frame_json(args, rep);
    if (r.validation_messages() != 0) {
        std::fprintf(stderr, "%s: %u validation messages\n", kProgram, r.validation_messages());
        return 1;
    }
    return 0;
}
