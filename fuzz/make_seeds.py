#!/usr/bin/env python3
"""Writes the seed corpora under fuzz/corpus/<target>/ from the repository's own files (scenes,
test models, goldens) and a few generated variants (GLB containers of the embedded glTF tests,
PNG colour types and bit depths, PFM byte orders, small EXR files). The files are committed; run this again after
adding sources: python3 fuzz/make_seeds.py. Python 3 standard library only. Licences: the glTF
sources are listed in tests/data/README.md; everything else is glint's own."""
import base64
import glob
import json
import os
import shutil
import struct
import zlib

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.path.join(ROOT, "fuzz", "corpus")


def exr(w, h, channels=(("A", 1), ("B", 1), ("G", 1), ("R", 1)), window=None, extra=b"", version=2,
        skip=(), value=lambda x, y, c: (x + 2 * y + c) / 8.0):
    """A single-part scanline OpenEXR file, uncompressed (one line per chunk), as the file layout
    specification describes it. `channels` are (name, pixel type: 0 uint, 1 half, 2 float), in
    alphabetical order as the format requires; `skip` leaves attributes out by name."""
    def attr(name, typ, data):
        if name in skip:
            return b""
        return name + b"\0" + typ + b"\0" + struct.pack("<i", len(data)) + data
    chl = b"".join(n.encode() + b"\0" + struct.pack("<iB3xii", t, 0, 1, 1) for n, t in channels) + b"\0"
    x0, y0, x1, y1 = window or (0, 0, w - 1, h - 1)
    header = (b"\x76\x2f\x31\x01" + struct.pack("<I", version) + attr(b"channels", b"chlist", chl) +
              attr(b"compression", b"compression", b"\0") +
              attr(b"dataWindow", b"box2i", struct.pack("<4i", x0, y0, x1, y1)) +
              attr(b"displayWindow", b"box2i", struct.pack("<4i", 0, 0, w - 1, h - 1)) +
              attr(b"lineOrder", b"lineOrder", b"\0") + attr(b"pixelAspectRatio", b"float", struct.pack("<f", 1)) +
              attr(b"screenWindowCenter", b"v2f", struct.pack("<2f", 0, 0)) +
              attr(b"screenWindowWidth", b"float", struct.pack("<f", 1)) + extra + b"\0")
    lines = h if window is None else 0
    chunks = []
    for y in range(lines):
        data = b""
        for c, (n, t) in enumerate(channels):
            fmt = {0: "<I", 1: "<e", 2: "<f"}[t]
            for x in range(w):
                v = value(x, y, c)
                data += struct.pack(fmt, int(v) if t == 0 else v)
        chunks.append(struct.pack("<ii", y0 + y, len(data)) + data)
    offset = len(header) + 8 * lines
    table = b""
    for c in chunks:
        table += struct.pack("<Q", offset)
        offset += len(c)
    return header + table + b"".join(chunks)


def put(target, name, data):
    d = os.path.join(OUT, target)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


def read(rel):
    with open(os.path.join(ROOT, rel), "rb") as f:
        return f.read()


shutil.rmtree(OUT, ignore_errors=True)

# Scenes: every scene the project ships.
for p in sorted(glob.glob(os.path.join(ROOT, "scenes", "*.json")) + glob.glob(os.path.join(ROOT, "scenes", "lecture", "*.json"))):
    put("scene_json", os.path.basename(p), read(os.path.relpath(p, ROOT)))

# glTF: the embedded test models; GLB: the same as binary containers.
for rel in ["tests/data/gltf/Box/Box.gltf", "tests/data/gltf/BoxVertexColors/BoxVertexColors.gltf",
            "tests/data/gltf/Triangle/Triangle.gltf", "tests/data/gltf/SimpleMeshes/SimpleMeshes.gltf"]:
    text = read(rel)
    put("gltf", os.path.basename(rel), text)
    doc = json.loads(text)
    uri = doc["buffers"][0].get("uri", "")
    if not uri.startswith("data:"):
        continue
    binary = base64.b64decode(uri.split(",", 1)[1])
    del doc["buffers"][0]["uri"]
    doc["buffers"][0]["byteLength"] = len(binary)
    j = json.dumps(doc).encode()
    while len(j) % 4:
        j += b" "
    while len(binary) % 4:
        binary += b"\0"
    body = struct.pack("<I", len(j)) + b"JSON" + j + struct.pack("<I", len(binary)) + b"BIN\0" + binary
    put("glb", os.path.basename(rel).replace(".gltf", ".glb"), b"glTF" + struct.pack("<II", 2, 12 + len(body)) + body)

# glTF features the test models do not have: a sparse accessor (over a bufferView, and over zeros)
# and an orthographic camera.
tri = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
sub = struct.pack("<2H", 1, 2) + struct.pack("<6f", 2, 0, 0, 0, 2, 0)
data = tri + sub
put("gltf", "SparseOrthographic.gltf", json.dumps({
    "asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0, 1]}],
    "nodes": [{"mesh": 0}, {"camera": 0, "translation": [0.5, 0.5, 3]}],
    "cameras": [{"type": "orthographic", "orthographic": {"xmag": 1, "ymag": 1, "znear": 0, "zfar": 10}}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}}]}],
    "accessors": [
        {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
         "sparse": {"count": 2, "indices": {"bufferView": 1, "componentType": 5123},
                    "values": {"bufferView": 2}}},
        {"componentType": 5126, "count": 3, "type": "VEC3",
         "sparse": {"count": 2, "indices": {"bufferView": 1, "componentType": 5123},
                    "values": {"bufferView": 2}}}],
    "bufferViews": [{"buffer": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 4},
                    {"buffer": 0, "byteOffset": 40, "byteLength": 24}],
    "buffers": [{"byteLength": len(data),
                 "uri": "data:application/octet-stream;base64," + base64.b64encode(data).decode()}]}).encode())

# OBJ + MTL in one input (fuzz/targets/obj.cpp).
cube = read("tests/data/obj/cube.obj").decode().replace("mtllib cube.mtl", "mtllib m.mtl")
put("obj", "cube.obj", cube + "\n#MTL\n" + read("tests/data/obj/cube.mtl").decode())
put("obj", "quad.obj", read("tests/data/obj/quad.obj"))
put("obj", "smooth_tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nvt 0 0\nvt 1 0\nvt 0 1\ns 1\nf 1/1/1 2/2/1 3/3/1\n")
put("obj", "concave.obj", "v 0 0 0\nv 2 0 0\nv 2 2 0\nv 1 1 0\nv 0 2 0\nf 1 2 3 4 5\nf -1 -2 -3\nl 1 2\n")

# PNG: a few goldens and every colour type / bit depth libpng expands.
for p in sorted(glob.glob(os.path.join(ROOT, "tests", "golden", "*.png")))[:6]:
    put("png", os.path.basename(p), read(os.path.relpath(p, ROOT)))


def chunk(tag, data):
    return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF)


def png(w, h, ctype, depth, extra=b""):
    bits = {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}[ctype] * depth
    row = (w * bits + 7) // 8
    raw = b"".join(b"\1" + bytes((x * 37 + y * 11) & 255 for x in range(row)) for y in range(h))
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, depth, ctype, 0, 0, 0)) + extra +
            chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


for ctype, depth in [(0, 1), (0, 8), (0, 16), (2, 8), (2, 16), (4, 8), (6, 16)]:
    put("png", "type%d_depth%d.png" % (ctype, depth), png(8, 8, ctype, depth))
put("png", "palette_trns.png", png(8, 8, 3, 4, chunk(b"PLTE", bytes(range(48))) + chunk(b"tRNS", b"\x00\x80")))
put("png", "gray_trns.png", png(8, 8, 0, 8, chunk(b"tRNS", b"\x00\x05")))

# PFM: both channel counts and byte orders.
put("pfm", "rgb_le.pfm", b"PF\n2 2\n-1.0\n" + struct.pack("<12f", *[i / 12 for i in range(12)]))
put("pfm", "rgb_be.pfm", b"PF\n2 2\n1.0\n" + struct.pack(">12f", *[i / 12 for i in range(12)]))
put("pfm", "gray.pfm", b"Pf\n3 1\n-1.0\n" + struct.pack("<3f", 0.0, 0.5, 1.0))

# EXR: half and float, RGBA, RGB and grey, a string attribute (what glint's own writer adds),
# an offset data window.
put("exr", "rgba_half.exr", exr(4, 3))
put("exr", "rgba_float.exr", exr(3, 2, channels=(("A", 2), ("B", 2), ("G", 2), ("R", 2))))
put("exr", "rgb_half.exr", exr(2, 2, channels=(("B", 1), ("G", 1), ("R", 1))))
put("exr", "grey.exr", exr(5, 1, channels=(("Y", 2),)))
put("exr", "text.exr", exr(2, 2, extra=b"glint.commit\0string\0" + struct.pack("<i", 3) + b"abc"))

# Galleries: the shipped one, and small ones that name s.json (fuzz/targets/gallery.cpp).
put("gallery", "gallery.json", read("scenes/gallery.json"))
put("gallery", "small.json", json.dumps({"title": "t", "columns": 2, "cell": [32, 32],
                                         "entries": [{"scene": "s.json", "label": "a", "shading": "flat",
                                                      "area_samples": 4, "pattern": "corners"},
                                                     {"scene": "s.json"}]}))

# CLI arguments, NUL-separated.
for i, line in enumerate([["render", "scene.json", "-o", "a.png", "--size", "64x64", "--msaa", "4"],
                          ["a.json", "--output=b.png", "--two-sided", "-q", "--area-samples", "16"],
                          ["--help"], ["x", "--shading", "flat", "--float", "f.pfm", "--", "--size"]]):
    put("args", "args%d" % i, "\0".join(line))
print("seeds written")
