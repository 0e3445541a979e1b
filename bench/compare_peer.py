#!/usr/bin/env python3
"""glint vs OpenGL peers (OSMesa, llvmpipe) on the same CPU, in one run (issues 6 and 9).

    python3 bench/compare_peer.py [--build build] [--reps 5] [--frames 30] [--markdown out.md]

Runs glint and glint_osmesa_peer on the same scenes in the same run, interleaved (A B A B ...,
one process per measurement), k repetitions each, and prints Markdown tables of medians and the
ratio glint/peer (< 1: glint is faster):

  1. warm frame time (render + readback into host memory; both programs report the median of
     --frames warm frames after one untimed first frame, and the process CPU time per frame; the
     table shows the medians over reps) at each --sizes for flat vs GL fixed-function flat,
     gouraud vs GL-FF gouraud, glint phong vs the GL 2 per-pixel program (peer --shading phong)
     and glint phong vs GL-FF gouraud;
  2. process start-to-PNG: `glint render ... -o x.png` vs `glint_osmesa_peer --once --out x.png`
     as whole processes, with Mesa's shader disk cache disabled (cold: MESA_SHADER_CACHE_DISABLE)
     and warm (the cache filled by an untimed run first). lavapipe's VkPipelineCache holds
     nothing (engine/vk/pipeline.h), so Mesa's disk cache is the pipeline cache that matters;
  3. a picture check: mean and max absolute difference (8-bit RGB) between the two programs'
     PNGs of the same scene at 512x512, so a fast-but-wrong peer would show.

Both sides load the scene with --compat gl defaults and msaa 1 (OSMesa has no MSAA), and run
with the same LP_NUM_THREADS (default: one per CPU, which is also llvmpipe's own default).
Only python3's standard library is used.
"""

import argparse
import json
import os
import platform
import shutil
import statistics
import struct
import subprocess
import sys
import tempfile
import time
import zlib

DEFAULT_SCENES = ["scenes/bench_sphere.json", "scenes/showcase.json", "scenes/many_lights.json"]
# Scenes that fixed-function GL cannot draw (many_lights: glTF range windows) are compared in
# Phong against the GL 2 per-pixel program only.
PHONG_ONLY = {"many_lights.json"}
# (glint shading, peer shading): the pairs the targets talk about.
FRAME_PAIRS = [("flat", "flat"), ("gouraud", "gouraud"), ("phong", "phong"), ("phong", "gouraud")]
# One rep's processes, glint and peer alternating.
FRAME_RUNS = [("glint", "flat"), ("peer", "flat"), ("glint", "gouraud"), ("peer", "gouraud"), ("glint", "phong"),
              ("peer", "phong")]
PEER_NAMES = {"flat": "GL-FF flat", "gouraud": "GL-FF gouraud", "phong": "GL 2 per-pixel"}


def run(cmd, env, capture=True):
    p = subprocess.run(cmd, env=env, stdout=subprocess.PIPE if capture else subprocess.DEVNULL,
                       stderr=subprocess.PIPE, text=True)
    if p.returncode != 0:
        sys.exit(f"compare_peer: {' '.join(cmd)} failed ({p.returncode}):\n{p.stderr}")
    return p.stdout


def frame_json(cmd, env):
    out = run(cmd, env)
    return json.loads(out.strip().splitlines()[-1])


def timed(cmd, env):
    """Wall time of a whole process, start to exit, in ms."""
    t0 = time.perf_counter()
    run(cmd, env, capture=False)
    return (time.perf_counter() - t0) * 1e3


def read_png_rgb(path):
    """8-bit, non-interlaced RGB/RGBA PNG -> (width, height, bytes of RGB rows, top row first)."""
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError(f"{path}: not a PNG")
    pos, idat, w = 8, [], None
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        pos += 12 + n
        if kind == b"IHDR":
            w, h, depth, ctype, _, _, interlace = struct.unpack(">IIBBBBB", body)
            if depth != 8 or ctype not in (2, 6) or interlace:
                raise ValueError(f"{path}: only 8-bit non-interlaced RGB/RGBA PNGs are read here")
            bpp = 3 if ctype == 2 else 4
        elif kind == b"IDAT":
            idat.append(body)
        elif kind == b"IEND":
            break
    raw = zlib.decompress(b"".join(idat))
    stride = w * bpp
    prev = bytearray(stride)
    out = bytearray()
    for y in range(h):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + ((a + b) >> 1)) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        prev = line
        if bpp == 4:
            rgb = bytearray(line)
            del rgb[3::4]
            out += rgb
        else:
            out += line
    return w, h, bytes(out)


def image_diff(a_path, b_path):
    """Mean abs difference over RGB channels (0..255), max difference, share of pixels > 8/255."""
    wa, ha, a = read_png_rgb(a_path)
    wb, hb, b = read_png_rgb(b_path)
    if (wa, ha) != (wb, hb):
        raise ValueError(f"{a_path} is {wa}x{ha}, {b_path} is {wb}x{hb}")
    total, worst, big = 0, 0, 0
    for i in range(0, len(a), 3):
        d = max(abs(a[i] - b[i]), abs(a[i + 1] - b[i + 1]), abs(a[i + 2] - b[i + 2]))
        total += abs(a[i] - b[i]) + abs(a[i + 1] - b[i + 1]) + abs(a[i + 2] - b[i + 2])
        worst = max(worst, d)
        big += d > 8
    n = wa * ha
    return total / (3 * n), worst, 100.0 * big / n


def fmt_ms(v):
    return f"{v:.2f}" if v < 100 else f"{v:.0f}"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default="build", help="CMake build folder (default: build)")
    ap.add_argument("--reps", type=int, default=5, help="repetitions of each measurement (default: 5)")
    ap.add_argument("--frames", type=int, default=30, help="warm frames per process (default: 30)")
    ap.add_argument("--sizes", default="512,1024,2048", help="square image sizes (default: 512,1024,2048)")
    ap.add_argument("--png-size", type=int, default=512, help="image size for start-to-PNG (default: 512)")
    ap.add_argument("--scenes", nargs="+", default=DEFAULT_SCENES)
    ap.add_argument("--lp-threads", type=int, default=os.cpu_count(),
                    help="LP_NUM_THREADS for both programs (default: one per CPU)")
    ap.add_argument("--markdown", help="also write the tables to this file")
    ap.add_argument("--keep", action="store_true", help="keep the temporary folder with both programs' PNGs")
    args = ap.parse_args()

    glint = os.path.join(args.build, "glint")
    frames = os.path.join(args.build, "bench", "glint_frames")
    peer = os.path.join(args.build, "bench", "glint_osmesa_peer")
    for exe in (glint, frames, peer):
        if not os.access(exe, os.X_OK):
            sys.exit(f"compare_peer: {exe} not found; build with GLINT_BUILD_BENCH=ON and libosmesa6-dev installed")
    # Run copies: a rebuild of the build folder during the run (a shared checkout) must neither
    # break the run nor change the programs half-way. All three link glint statically.
    tmp = tempfile.mkdtemp(prefix="glint_compare_peer.")
    snapshot = []
    for exe in (glint, frames, peer):
        copy = os.path.join(tmp, os.path.basename(exe))
        shutil.copy2(exe, copy)
        snapshot.append(copy)
    glint, frames, peer = snapshot
    env = dict(os.environ, LP_NUM_THREADS=str(args.lp_threads))
    cold_env = dict(env, MESA_SHADER_CACHE_DISABLE="true")
    sizes = [int(s) for s in args.sizes.split(",")]
    lines = []

    def emit(s=""):
        print(s, flush=True)
        lines.append(s)

    devices = {}
    # 1. Warm frame time. Per (scene, size) and rep: glint and peer alternate, one process each.
    frame_rows = []
    for scene in args.scenes:
        for size in sizes:
            res = {}
            for rep in range(args.reps):
                # glint and peer alternate; odd reps run the sequence backwards so that drift
                # (thermal, page cache) does not favour one side.
                runs = FRAME_RUNS
                if os.path.basename(scene) in PHONG_ONLY:
                    runs = [r for r in FRAME_RUNS if r[1] == "phong"]
                order = runs if rep % 2 == 0 else runs[::-1]
                for side, shading in order:
                    exe = frames if side == "glint" else peer
                    j = frame_json([exe, scene, "--shading", shading, "--size", f"{size}x{size}",
                                    "--frames", str(args.frames)], env)
                    res.setdefault((side, shading), []).append(j["median_ms"])
                    res.setdefault((side, shading, "cpu"), []).append(j["cpu_ms"])
                    res[(side, "meta")] = j
                    devices[side] = j["device"]
            for g_shading, p_shading in FRAME_PAIRS:
                if (g_shading, p_shading) != ("phong", "phong") and os.path.basename(scene) in PHONG_ONLY:
                    continue
                g = statistics.median(res[("glint", g_shading)])
                p = statistics.median(res[("peer", p_shading)])
                gc = statistics.median(res[("glint", g_shading, "cpu")])
                pc = statistics.median(res[("peer", p_shading, "cpu")])
                meta = res[("peer", "meta")]
                frame_rows.append((scene, size, g_shading, p_shading, g, p, gc, pc, meta))
            print(f"  measured {scene} {size}x{size}", file=sys.stderr, flush=True)

    # 2. Start-to-PNG, whole processes, and 3. the picture check from the same PNGs.
    png_rows, diff_rows = [], []
    ps = args.png_size
    for scene in args.scenes:
        for shading in ("flat", "gouraud", "phong"):
            if shading != "phong" and os.path.basename(scene) in PHONG_ONLY:
                continue
            name = os.path.splitext(os.path.basename(scene))[0]
            g_png = os.path.join(tmp, f"{name}.{shading}.glint.png")
            p_png = os.path.join(tmp, f"{name}.{shading}.peer.png")
            g_cmd = [glint, "render", scene, "--compat", "gl", "--shading", shading, "--size", f"{ps}x{ps}",
                     "--msaa", "1", "-q", "-o", g_png]
            p_cmd = [peer, scene, "--shading", shading, "--size", f"{ps}x{ps}", "--once", "--out", p_png]
            times = {}
            for label, e in (("cold", cold_env), ("warm", env)):
                if label == "warm":
                    timed(g_cmd, e)  # fill Mesa's shader disk cache for both programs
                    timed(p_cmd, e)
                for rep in range(args.reps):
                    times.setdefault(("glint", label), []).append(timed(g_cmd, e))
                    times.setdefault(("peer", label), []).append(timed(p_cmd, e))
            for label in ("cold", "warm"):
                png_rows.append((scene, shading, label, statistics.median(times[("glint", label)]),
                                 statistics.median(times[("peer", label)])))
            diff_rows.append((scene, shading) + image_diff(g_png, p_png))
            print(f"  measured start-to-PNG {scene} {shading}", file=sys.stderr, flush=True)

    cpu = "unknown CPU"
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    load = os.getloadavg()
    cmd = "python3 bench/compare_peer.py " + " ".join(sys.argv[1:])
    emit(f"Machine: {cpu}, {os.cpu_count()} CPUs, {platform.system()} {platform.release()}; "
         f"LP_NUM_THREADS={args.lp_threads}; load average at the end {load[0]:.2f} / {load[1]:.2f} (1 / 5 min).")
    emit(f"glint: Vulkan on {devices.get('glint', '?')} (lavapipe); peers: OpenGL fixed-function (flat, gouraud) and "
         f"an OpenGL 2 per-pixel GLSL program (phong) through OSMesa on {devices.get('peer', '?')}; both processes "
         f"keep glibc's heap resident (glint/heap.h).")
    emit(f"Command: `{cmd.strip()}`; {args.reps} interleaved repetitions, medians; ratio = glint / peer "
         f"(< 1: glint faster).")
    emit()
    emit(f"### Warm frame time (render + readback, ms; median of {args.frames} frames per process, "
         f"median over {args.reps} processes; CPU: process CPU time per frame, all threads)")
    emit()
    emit("| scene | size | glint | peer | glint ms | peer ms | glint/peer | glint/peer (CPU) |")
    emit("|---|---|---|---|---:|---:|---:|---:|")
    for scene, size, gs, pshad, g, p, gc, pc, meta in frame_rows:
        label = f"{os.path.basename(scene)} ({meta['triangles']} tris, {meta['lights']} lights)"
        emit(f"| {label} | {size}² | {gs} | {PEER_NAMES[pshad]} | {fmt_ms(g)} | {fmt_ms(p)} | {g / p:.2f} | "
             f"{gc / pc:.2f} |")
    emit()
    emit(f"### Process start-to-PNG ({ps}², ms, whole process, median over {args.reps})")
    emit()
    emit("| scene | shading | Mesa shader cache | glint render | peer --once | glint/peer |")
    emit("|---|---|---|---:|---:|---:|")
    for scene, shading, label, g, p in png_rows:
        emit(f"| {os.path.basename(scene)} | {shading} | {label} | {fmt_ms(g)} | {fmt_ms(p)} | {g / p:.2f} |")
    emit()
    emit(f"### Picture check: glint --compat gl vs the peer ({ps}², 8-bit RGB)")
    emit()
    emit("| scene | shading | mean abs diff (of 255) | max diff | pixels off by > 8 |")
    emit("|---|---|---:|---:|---:|")
    for scene, shading, mean, worst, big in diff_rows:
        emit(f"| {os.path.basename(scene)} | {shading} | {mean:.3f} | {worst} | {big:.2f}% |")
    if args.markdown:
        with open(args.markdown, "w") as f:
            f.write("\n".join(lines) + "\n")
    if args.keep:
        print(f"compare_peer: PNGs kept in {tmp}", file=sys.stderr)
    else:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
