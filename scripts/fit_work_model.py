#!/usr/bin/env python3
"""Fits --quality auto's work model (engine/accuracy/work_model.h) to measured frame times.

Renders a sphere over a floor at 512x512 in every mode, at tessellation levels 8..128, with 1 and
16 point lights, at 1x and 4x MSAA (`glint render --benchmark 25`, the fastest warm frame: the machine is shared, and the minimum is what contention cannot inflate), counts
the evaluation points of each frame, and fits by least squares
    frame_ms = c0 + c_msaa * pixels * [msaa 4] + c_raster * covered + c_tri * triangles
             + lights * (c_flat * polygons[flat] + c_vertex * vertices[gouraud] + c_pixel * covered[phong])
             + c_msaa_pixel * lights * covered[phong] * [msaa 4]
with the triangle term scaled by max(1, sqrt(T / 4000)): lavapipe's cost per triangle grows as
triangles shrink below a few pixels (65k triangles cost 60x what 4k do, not 16x).
The coefficients are printed in the form work_model.h keeps them.

usage: scripts/fit_work_model.py BUILD_DIR
"""
import json, os, struct, subprocess, sys, tempfile, zlib


def covered_pixels(png_path, background=(0, 0, 0)):
    data = open(png_path, "rb").read()
    pos, idat, w, h = 8, b"", 0, 0
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h, depth, ctype = struct.unpack(">IIBB", body[:10])
            assert depth == 8 and ctype == 6, "8-bit RGBA expected"
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw = zlib.decompress(idat)
    stride, prev, count = 4 * w, bytearray(4 * w), 0
    for y in range(h):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - 4] if i >= 4 else 0
            b = prev[i]
            c = prev[i - 4] if i >= 4 else 0
            if f == 1: line[i] = (line[i] + a) & 255
            elif f == 2: line[i] = (line[i] + b) & 255
            elif f == 3: line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        count += sum(1 for x in range(w) if tuple(line[4 * x:4 * x + 3]) != background)
        prev = line
    return count


def scene(mode, level, lights, msaa):
    return {
        "camera": {"eye": [0, 1.2, 3.6], "target": [0, 0.2, 0], "fov_y_deg": 45},
        "image": {"width": 512, "height": 512, "background": [0, 0, 0]},
        "render": {"shading": mode, "msaa": msaa, "light_culling": False},
        "materials": {"m": {"kd": [0.7, 0.5, 0.4], "ks": [0.5, 0.5, 0.5], "shininess": 40}},
        "objects": [{"shape": {"type": "sphere"}, "tessellation": level, "material": "m"}],
        "lights": [{"type": "point", "position": [2 * (i % 4) - 3, 3, 2 + (i // 4)],
                    "diffuse": [1.0 / lights] * 3, "specular": [1.0 / lights] * 3} for i in range(lights)],
    }


def main():
    glint = os.path.join(sys.argv[1], "glint")
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for mode in ("flat", "gouraud", "phong"):
            for level in (8, 32, 128):
                for lights in (1, 16):
                    for msaa in (1, 4):
                        path = os.path.join(tmp, "s.json")
                        json.dump(scene(mode, level, lights, msaa), open(path, "w"))
                        png = os.path.join(tmp, "s.png")
                        out = subprocess.run([glint, "render", path, "--benchmark", "25", "-q", "-o", png],
                                             capture_output=True, text=True, check=True).stdout
                        b = json.loads(out)
                        seg, rings = 2 * level, level
                        rows.append({"mode": mode, "msaa": msaa, "lights": lights, "ms": b["min_ms"],
                                     "pixels": 512 * 512, "covered": covered_pixels(png),
                                     "triangles": b["triangles"], "polygons": seg * rings,
                                     "vertices": (seg + 1) * (rings + 1)})
                        print(json.dumps(rows[-1]), flush=True)
    # Each weight from one controlled pair of frames (a least-squares fit over all rows is
    # ill-conditioned here: the covered pixels hardly vary, and lavapipe's cost per triangle is not
    # linear), in units of one Phong light evaluation at one pixel.
    def row(mode, level_tris, lights, msaa):
        return next(r for r in rows if r["mode"] == mode and r["triangles"] == level_tris and r["lights"] == lights
                    and r["msaa"] == msaa)
    tris = sorted({r["triangles"] for r in rows})  # levels 8, 32, 128
    t8, t32, t128 = tris
    def per_light(mode, t, count):
        a, b = row(mode, t, 1, 1), row(mode, t, 16, 1)
        return (b["ms"] - a["ms"]) / (15 * count(a))
    unit = per_light("phong", t8, lambda r: r["covered"])
    w = {
        "phong pixel-light (ms)": unit,
        "gouraud vertex-light": per_light("gouraud", t32, lambda r: r["vertices"]) / unit,
        "flat polygon-light": per_light("flat", t32, lambda r: r["polygons"]) / unit,
        "triangle (4k vs 224)": (row("gouraud", t32, 1, 1)["ms"] - row("gouraud", t8, 1, 1)["ms"]) / (t32 - t8) / unit,
        "triangle (65k vs 4k)": (row("gouraud", t128, 1, 1)["ms"] - row("gouraud", t32, 1, 1)["ms"]) / (t128 - t32) / unit,
        "msaa4 per image pixel": (row("gouraud", t8, 1, 4)["ms"] - row("gouraud", t8, 1, 1)["ms"]) / (512 * 512) / unit,
        "msaa4 Phong shading factor": (row("phong", t8, 16, 4)["ms"] - row("phong", t8, 1, 4)["ms"]) /
                                      (row("phong", t8, 16, 1)["ms"] - row("phong", t8, 1, 1)["ms"]),
    }
    for k, v in w.items():
        print(f"{k}: {v:.3g}")


if __name__ == "__main__":
    main()
