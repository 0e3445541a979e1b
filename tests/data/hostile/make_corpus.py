#!/usr/bin/env python3
"""Writes the hostile corpus (tests/data/hostile/*/...) and its one table, table.tsv.

Every row names a file, the glint command that reads it, the exit code the CLI contract requires
and a fragment of the message that names the fault. tests/hostile_corpus_test.cpp replays the
table; it also requires that the message name the file itself and that no output file appear.
The expectations are written here from the contract (docs/scene-format.md, the limits in the
loaders), not taken from glint's output.

Run from anywhere: python3 tests/data/hostile/make_corpus.py. The files are committed, so the
test does not depend on running this. Python 3 standard library only.
"""
import json
import os
import struct
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
rows = []

RENDER = "render {file} -o {out}.png"
GALLERY = "gallery {file} --out {out}.png"
DIFF_PNG = "diff {file} {dir}/png/ok16.png"
DIFF_PFM = "diff {file} {dir}/pfm/ok4.pfm"
DIFF_EXR = "diff {file} {dir}/exr/ok4.exr"


def put(rel, data, cmd, code, fragment):
    path = os.path.join(HERE, rel)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    if isinstance(data, str):
        data = data.encode("utf-8")
    with open(path, "wb") as f:
        f.write(data)
    if cmd is not None:
        assert "\t" not in fragment and "\n" not in fragment
        rows.append((rel, cmd, code, fragment))


# ---- scene JSON ------------------------------------------------------------------------------

def scene(**parts):
    doc = {"image": {"width": 16, "height": 16}, "objects": [{"shape": {"type": "sphere"}}],
           "lights": [{"type": "point", "position": [2, 2, 2]}]}
    doc.update(parts)
    return json.dumps(doc)


S = "scene/"
put(S + "empty.json", "", RENDER, 2, "invalid JSON")
put(S + "not_json.json", "this is not json", RENDER, 2, "invalid JSON")
put(S + "truncated.json", scene()[:-7], RENDER, 2, "invalid JSON")
put(S + "top_level_array.json", "[1, 2, 3]", RENDER, 2, "a JSON object")
put(S + "number_overflow.json", '{"image": {"width": 1e9999}}', RENDER, 2, "invalid JSON")
put(S + "negative_overflow.json", '{"ambient": -1e400}', RENDER, 2, "invalid JSON")
put(S + "nested_100001.json", "[" * 100001, RENDER, 2, "nested deeper than 64 levels")
put(S + "nested_65_objects.json", '{"a":' * 65 + "1" + "}" * 65, RENDER, 2, "nested deeper than 64 levels")
put(S + "duplicate_key.json", '{"image": {"width": 16, "width": 32}}', RENDER, 2, "image.width: duplicate key")
put(S + "nul_byte.json", b'{"image": {"width": 16}\x00}', RENDER, 2, "invalid JSON")
put(S + "bad_utf8.json", b'{"_c": "\xff\xfe", "objects": []}', RENDER, 2, "invalid JSON")
put(S + "nan_literal.json", '{"ambient": NaN}', RENDER, 2, "invalid JSON")
put(S + "comment.json", '// a comment\n{}', RENDER, 2, "invalid JSON")
put(S + "unknown_field.json", scene(colour=1), RENDER, 2, "colour: unknown field")
put(S + "width_zero.json", scene(image={"width": 0, "height": 16}), RENDER, 2, "image.width")
put(S + "width_too_big.json", scene(image={"width": 16385, "height": 16}), RENDER, 2, "image.width")
put(S + "width_fraction.json", scene(image={"width": 16.5, "height": 16}), RENDER, 2, "image.width")
put(S + "width_string.json", scene(image={"width": "16", "height": 16}), RENDER, 2, "image.width")
put(S + "image_not_object.json", scene(image=[16, 16]), RENDER, 2, "image")
put(S + "msaa_3.json", scene(render={"msaa": 3}), RENDER, 2, "render.msaa")
put(S + "shading_unknown.json", scene(render={"shading": "toon"}), RENDER, 2, "render.shading")
put(S + "area_samples_huge.json", scene(render={"area_samples": 4097}), RENDER, 2, "render.area_samples")
put(S + "fov_180.json", scene(camera={"fov_y_deg": 180}), RENDER, 2, "camera.fov_y_deg")
put(S + "eye_is_target.json", scene(camera={"eye": [0, 0, 0], "target": [0, 0, 0]}), RENDER, 2, "camera")
put(S + "camera_ortho_with_fov.json", scene(camera={"projection": "orthographic", "fov_y_deg": 30}), RENDER, 2,
    "camera.fov_y_deg")
put(S + "camera_ortho_height_and_ymag.json",
    scene(camera={"projection": "orthographic", "height": 2, "ymag": 1}), RENDER, 2, "camera.ymag")
put(S + "camera_ortho_height_zero.json", scene(camera={"projection": "orthographic", "height": 0}), RENDER, 2,
    "camera.height")
put(S + "camera_ortho_near_negative.json", scene(camera={"projection": "orthographic", "near": -1}), RENDER, 2,
    "camera.near")
put(S + "camera_height_perspective.json", scene(camera={"height": 2}), RENDER, 2, "camera.height")
put(S + "camera_projection_unknown.json", scene(camera={"projection": "fisheye"}), RENDER, 2, "camera.projection")
put(S + "camera_string_not_auto.json", scene(camera="front"), RENDER, 2, "camera: expected a camera object or \"auto\"")
put(S + "coordinate_huge.json", scene(camera={"eye": [1e300, 0, 0]}), RENDER, 2, "camera.eye[0]")
put(S + "kd_negative.json", scene(materials={"m": {"kd": -1}}), RENDER, 2, "materials.m.kd")
put(S + "shininess_huge.json", scene(materials={"m": {"shininess": 1e5}}), RENDER, 2, "materials.m.shininess")
put(S + "material_not_object.json", scene(materials={"m": [1, 2]}), RENDER, 2, "materials.m")
put(S + "objects_not_array.json", scene(objects={"shape": "sphere"}), RENDER, 2, "objects")
put(S + "object_not_object.json", scene(objects=[42]), RENDER, 2, "objects[0]")
put(S + "shape_unknown.json", scene(objects=[{"shape": {"type": "klein_bottle"}}]), RENDER, 2, "objects[0].shape.type")
put(S + "segments_2.json", scene(objects=[{"shape": {"type": "sphere", "segments": 2}}]), RENDER, 2,
    "objects[0].shape.segments")
put(S + "segments_huge.json", scene(objects=[{"shape": {"type": "sphere", "segments": 65537}}]), RENDER, 2,
    "objects[0].shape.segments")
put(S + "shape_faces_over_limit.json",
    scene(objects=[{"shape": {"type": "sphere", "segments": 4096, "rings": 4096}}]), RENDER, 2, "objects[0].shape")
put(S + "scale_zero.json", scene(objects=[{"shape": {"type": "cube"}, "scale": 0}]), RENDER, 2, "objects[0].scale")
put(S + "unknown_material.json", scene(objects=[{"shape": {"type": "cube"}, "material": "nope"}]), RENDER, 2,
    "objects[0].material")
put(S + "mesh_traversal.json", scene(objects=[{"mesh": "../../etc/passwd.obj"}]), RENDER, 2, "objects[0].mesh")
put(S + "mesh_absolute.json", scene(objects=[{"mesh": "/etc/passwd.obj"}]), RENDER, 2, "objects[0].mesh")
put(S + "mesh_scheme.json", scene(objects=[{"mesh": "http://example.com/a.gltf"}]), RENDER, 2, "objects[0].mesh")
put(S + "mesh_missing.json", scene(objects=[{"mesh": "no_such_model.obj"}]), RENDER, 2, "objects[0].mesh")
put(S + "light_type_unknown.json", scene(lights=[{"type": "laser"}]), RENDER, 2, "lights[0].type")
put(S + "spot_cutoff_95.json",
    scene(lights=[{"type": "spot", "position": [0, 1, 0], "direction": [0, -1, 0], "cutoff_deg": 95}]), RENDER, 2,
    "lights[0].cutoff_deg")
put(S + "direction_zero.json", scene(lights=[{"type": "directional", "direction": [0, 0, 0]}]), RENDER, 2,
    "lights[0].direction")
put(S + "attenuation_zero.json", scene(lights=[{"type": "point", "position": [1, 1, 1], "attenuation": [0, 0, 0]}]),
    RENDER, 2, "lights[0].attenuation")
put(S + "area_samples_over.json",
    scene(lights=[{"type": "area", "center": [0, 2, 0], "u": [1, 0, 0], "v": [0, 0, 1], "samples": [65, 64]}]),
    RENDER, 2, "lights[0].samples")
put(S + "too_many_lights.json", scene(lights=[{"type": "point", "position": [1, 1, 1]}] * 1025), RENDER, 2, "lights")
put(S + "light_samples_over.json",
    scene(lights=[{"type": "area", "center": [0, 2, 0], "u": [1, 0, 0], "v": [0, 0, 1], "samples": [64, 64]}] * 17),
    RENDER, 2, "point samples")
# Legal in every field, too big together: refused before any allocation (resource_budget.h). As a
# PNG this frame is drawn in 4096^2 tiles (minutes of work, so not run here; tests/tiled_render_test
# covers tiling); as a float image it is 4 GiB of host memory, which no tiling reduces.
put(S + "huge_frame_msaa.json",
    scene(image={"width": 16384, "height": 16384}, render={"msaa": 4},
          objects=[{"shape": {"type": "sphere", "segments": 2048, "rings": 2048}}]),
    "render {file} -o {out}.exr", 2, "the image is too large")
put(S + "huge_work_phong.json",
    scene(image={"width": 8192, "height": 8192},
          lights=[{"type": "area", "center": [0, 2, 0], "u": [1, 0, 0], "v": [0, 0, 1], "samples": [64, 64]}] * 15),
    RENDER, 2, "the frame is too much work")

# Shadows (docs/scene-format.md, "Shadows"): a light's "shadows" is a bool; render.shadows is a
# bool or an object of settings, each with its type and range (resolution [16, 8192] texels,
# bias and slope_bias [0, 100] texels, filter none|pcf|smooth, area per_sample|shared).
def shadows(value):
    return scene(render={"shadows": value})


put(S + "light_shadows_string.json", scene(lights=[{"type": "point", "position": [2, 2, 2], "shadows": "yes"}]),
    RENDER, 2, "lights[0].shadows")
put(S + "shadows_string.json", shadows("on"), RENDER, 2, "render.shadows: expected true, false or an object")
put(S + "shadows_number.json", shadows(1), RENDER, 2, "render.shadows: expected true, false or an object")
put(S + "shadows_unknown_key.json", shadows({"blur": 2}), RENDER, 2, "render.shadows.blur: unknown field")
put(S + "shadows_all_string.json", shadows({"all": "true"}), RENDER, 2, "render.shadows.all")
put(S + "shadow_resolution_5.json", shadows({"resolution": 5}), RENDER, 2, "render.shadows.resolution")
put(S + "shadow_resolution_8193.json", shadows({"resolution": 8193}), RENDER, 2, "render.shadows.resolution")
put(S + "shadow_resolution_fraction.json", shadows({"resolution": 512.5}), RENDER, 2, "render.shadows.resolution")
put(S + "shadow_resolution_string.json", shadows({"resolution": "1024"}), RENDER, 2, "render.shadows.resolution")
put(S + "shadow_bias_negative.json", shadows({"bias": -1}), RENDER, 2, "render.shadows.bias")
put(S + "shadow_slope_bias_101.json", shadows({"slope_bias": 101}), RENDER, 2, "render.shadows.slope_bias")
put(S + "shadow_filter_soft.json", shadows({"filter": "soft"}), RENDER, 2, "render.shadows.filter")
put(S + "shadow_area_dash.json", shadows({"area": "per-sample"}), RENDER, 2, "render.shadows.area")
# Legal in every field, too big together: a 16x16 area light casting per sample is 256 cubes of 6
# maps, 1536 x 8192^2 x 4 bytes = 384 GiB, refused before any allocation (the maps are one array,
# over the 2 GiB image limit), from the file or from the flags, by all lights or by one.
area_16x16 = {"type": "area", "center": [0, 2, 0], "u": [1, 0, 0], "v": [0, 0, 1], "samples": [16, 16]}
HUGE_MAPS = "render.shadows: 1536 shadow maps of 8192^2 need"
put(S + "shadow_maps_huge.json", scene(lights=[area_16x16], render={"shadows": {"resolution": 8192}}), RENDER, 2,
    HUGE_MAPS)
put(S + "shadow_maps_huge_one_light.json",
    scene(lights=[dict(area_16x16, shadows=True)], render={"shadows": {"all": False, "resolution": 8192}}), RENDER,
    2, HUGE_MAPS)
put(S + "area_light_16x16.json", scene(lights=[area_16x16]), RENDER + " --shadows --shadow-resolution 8192", 2,
    HUGE_MAPS)

# ---- gallery files (F1, F2) ------------------------------------------------------------------

G = "gallery/"
put(G + "scene.json", scene(), None, 0, "")  # a good scene the galleries below may name
put(G + "number_overflow.json", '{"entries": [{"scene": "scene.json"}], "title": 1e9999}', GALLERY, 2, "invalid JSON")
put(G + "negative_overflow.json", '{"entries": [{"scene": "scene.json"}], "title": -1e400}', GALLERY, 2,
    "invalid JSON")
put(G + "columns_overflow.json", '{"entries": [{"scene": "scene.json"}], "columns": 1e9999}', GALLERY, 2,
    "invalid JSON")
put(G + "nested_100001.json", "[" * 100001, GALLERY, 2, "nested deeper than 64 levels")
put(G + "nested_in_entry.json", '{"entries": [' + "[" * 70 + "]" * 70 + "]}", GALLERY, 2,
    "nested deeper than 64 levels")
put(G + "duplicate_key.json", '{"entries": [], "entries": []}', GALLERY, 2, "duplicate key")
put(G + "empty.json", "", GALLERY, 2, "invalid JSON")
put(G + "top_level_array.json", "[]", GALLERY, 2, "a gallery")
put(G + "entries_missing.json", '{"title": "x"}', GALLERY, 2, "entries")
put(G + "entries_empty.json", '{"entries": []}', GALLERY, 2, "entries")
put(G + "entries_not_array.json", '{"entries": {"scene": "scene.json"}}', GALLERY, 2, "entries")
put(G + "entry_not_object.json", '{"entries": ["scene.json"]}', GALLERY, 2, "entries[0]")
put(G + "entry_traversal.json", '{"entries": [{"scene": "../../../etc/passwd"}]}', GALLERY, 2, "entries[0].scene")
put(G + "entry_absolute.json", '{"entries": [{"scene": "/etc/passwd"}]}', GALLERY, 2, "entries[0].scene")
put(G + "entry_missing_scene.json", '{"entries": [{"scene": "nope.json"}]}', GALLERY, 2, "entries[0].scene: no such scene file")
put(G + "columns_zero.json", '{"entries": [{"scene": "scene.json"}], "columns": 0}', GALLERY, 2, "columns")
put(G + "cell_wrong.json", '{"entries": [{"scene": "scene.json"}], "cell": [8]}', GALLERY, 2, "cell")
put(G + "cell_huge.json", '{"entries": [{"scene": "scene.json"}], "cell": [65536, 16]}', GALLERY, 2, "cell[0]")
put(G + "unknown_field.json", '{"entries": [{"scene": "scene.json"}], "colums": 3}', GALLERY, 2, "colums")
put(G + "shading_unknown.json", '{"entries": [{"scene": "scene.json", "shading": "toon"}]}', GALLERY, 2,
    "entries[0].shading")

# ---- glTF and GLB ----------------------------------------------------------------------------

L = "gltf/"


def b64(data):
    import base64
    return "data:application/octet-stream;base64," + base64.b64encode(data).decode()


TRI = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)


def gltf(**parts):
    doc = {"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
           "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
           "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                          "min": [0, 0, 0], "max": [1, 1, 0]}],
           "bufferViews": [{"buffer": 0, "byteLength": len(TRI)}],
           "buffers": [{"byteLength": len(TRI), "uri": b64(TRI)}]}
    doc.update(parts)
    return json.dumps(doc)


def gl(name, doc, fragment, code=2):
    put(L + name, doc, RENDER, code, fragment)


def with_(key, value):
    return gltf(**{key: value})


gl("empty.gltf", "", "invalid JSON")
gl("not_json.gltf", "glTF? no", "invalid JSON")
gl("top_level_array.gltf", "[]", "object")
gl("number_overflow.gltf", gltf()[:-1] + ', "extras": 1e9999}', "invalid JSON")
gl("nested_100001.gltf", "[" * 100001, "nested deeper than 64 levels")
gl("duplicate_key.gltf", gltf()[:-1] + ', "scene": 0}', "duplicate key")
gl("no_asset.gltf", json.dumps({"scenes": []}), "asset")
gl("version_1.gltf", with_("asset", {"version": "1.0"}), "asset.version: only glTF 2.0")
gl("asset_not_object.gltf", with_("asset", "2.0"), "asset: expected an object")
gl("nodes_not_array.gltf", with_("nodes", {"mesh": 0}), "nodes: expected an array")
gl("node_not_object.gltf", with_("nodes", [0]), "nodes[0]: expected an object")
gl("node_mesh_string.gltf", with_("nodes", [{"mesh": "0"}]), "nodes[0].mesh: expected a non-negative integer")
gl("node_mesh_negative.gltf", with_("nodes", [{"mesh": -1}]), "nodes[0].mesh: expected a non-negative integer")
gl("node_mesh_fraction.gltf", with_("nodes", [{"mesh": 0.5}]), "nodes[0].mesh: expected a non-negative integer")
gl("node_mesh_missing.gltf", with_("nodes", [{"mesh": 7}]), "mesh 7 does not exist")
gl("node_children_not_array.gltf", with_("nodes", [{"mesh": 0, "children": 1}]), "nodes[0].children")
gl("node_matrix_strings.gltf", with_("nodes", [{"mesh": 0, "matrix": ["1"] * 16}]), "nodes[0].matrix[0]")
gl("node_cycle_self.gltf", with_("nodes", [{"mesh": 0, "children": [0]}]), "nodes[0]")
gl("node_cycle_pair.gltf", with_("nodes", [{"mesh": 0, "children": [1]}, {"children": [0]}]), "nodes[")
gl("node_two_parents.gltf",
   gltf(scenes=[{"nodes": [0, 1]}], nodes=[{"children": [2]}, {"children": [2]}, {"mesh": 0}]), "nodes[2]")
gl("node_child_missing.gltf", with_("nodes", [{"mesh": 0, "children": [5]}]), "nodes[0]")
chain = [{"children": [i + 1]} for i in range(5000)] + [{"mesh": 0}]
# A legal deep graph: drawn, without recursion deep enough to overflow the stack.
gl("node_chain_5000.gltf", with_("nodes", chain), "", 0)
gl("scene_missing.gltf", gltf(scene=3), "scene")
gl("scene_nodes_missing.gltf", with_("scenes", [{"nodes": [9]}]), "9")
gl("scenes_not_array.gltf", with_("scenes", {"nodes": [0]}), "scenes: expected an array")
gl("meshes_not_array.gltf", with_("meshes", 1), "meshes: expected an array")
gl("primitives_object.gltf", with_("meshes", [{"primitives": {"attributes": {"POSITION": 0}}}]),
   "meshes[0].primitives: expected an array")
gl("attributes_array.gltf", with_("meshes", [{"primitives": [{"attributes": [0]}]}]),
   "meshes[0].primitives[0].attributes: expected an object")
gl("position_string.gltf", with_("meshes", [{"primitives": [{"attributes": {"POSITION": "0"}}]}]),
   "meshes[0].primitives[0].attributes.POSITION")
gl("mode_points.gltf", with_("meshes", [{"primitives": [{"attributes": {"POSITION": 0}, "mode": 0}]}]), "POINTS")
gl("mode_unknown.gltf", with_("meshes", [{"primitives": [{"attributes": {"POSITION": 0}, "mode": 9}]}]), "mode 9")
gl("indices_missing_accessor.gltf",
   with_("meshes", [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 4}]}]), "indices accessor out of bounds")
gl("accessor_count_huge.gltf",
   with_("accessors", [{"bufferView": 0, "componentType": 5126, "count": 2 ** 62, "type": "VEC3"}]), "count")
gl("accessor_count_stride_overflow.gltf",
   gltf(accessors=[{"bufferView": 0, "componentType": 5126, "count": 16000000, "type": "VEC3"}],
        bufferViews=[{"buffer": 0, "byteLength": len(TRI), "byteStride": 252}]), "past the end")
gl("accessor_offset_huge.gltf",
   with_("accessors", [{"bufferView": 0, "byteOffset": 2 ** 63, "componentType": 5126, "count": 3, "type": "VEC3"}]),
   "accessors[0]")
gl("accessor_past_view.gltf",
   with_("accessors", [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3"}]), "past the end")
gl("accessor_type_vec2.gltf",
   with_("accessors", [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC2"}]), "type must be VEC3")
gl("accessor_component_bad.gltf",
   with_("accessors", [{"bufferView": 0, "componentType": 1234, "count": 3, "type": "VEC3"}]), "componentType")
gl("accessor_count_string.gltf",
   with_("accessors", [{"bufferView": 0, "componentType": 5126, "count": "3", "type": "VEC3"}]),
   "accessors[0].count: expected a non-negative integer")


# Sparse accessors: TRI's positions, then a bufferView 1 of substitution indices (`index_bytes`)
# and a bufferView 2 of values (`value_bytes`). The contract: indices strictly ascending and below
# the accessor's count, an unsigned index type, every byte inside its view; an accessor without a
# bufferView holds at most max(65536, 16 x sparse.count) elements.
def sparse_gltf(sparse, index_bytes=struct.pack("<B", 1), value_bytes=struct.pack("<3f", 0, 2, 0), **accessor):
    data = TRI + index_bytes + b"\0" * (-len(index_bytes) % 4) + value_bytes
    values_at = len(TRI) + len(index_bytes) + (-len(index_bytes) % 4)
    acc = {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "sparse": sparse}
    acc.update(accessor)
    acc = {k: v for k, v in acc.items() if v is not None}
    return gltf(accessors=[acc],
                bufferViews=[{"buffer": 0, "byteLength": len(TRI)},
                             {"buffer": 0, "byteOffset": len(TRI), "byteLength": len(index_bytes)},
                             {"buffer": 0, "byteOffset": values_at, "byteLength": len(value_bytes)}],
                buffers=[{"byteLength": len(data), "uri": b64(data)}])


def sparse_part(count=1, index_type=5121, index_view=1, value_view=2, index_offset=0):
    return {"count": count, "indices": {"bufferView": index_view, "componentType": index_type, "byteOffset": index_offset},
            "values": {"bufferView": value_view}}


gl("accessor_sparse_not_ascending.gltf",
   sparse_gltf(sparse_part(2), struct.pack("<2B", 2, 1), struct.pack("<6f", 0, 2, 0, 2, 0, 0)),
   "accessors[0].sparse.indices: must be strictly ascending")
gl("accessor_sparse_repeated_index.gltf",
   sparse_gltf(sparse_part(2), struct.pack("<2B", 1, 1), struct.pack("<6f", 0, 2, 0, 2, 0, 0)),
   "accessors[0].sparse.indices: must be strictly ascending")
gl("accessor_sparse_index_past_count.gltf", sparse_gltf(sparse_part(1), struct.pack("<B", 3)),
   "accessors[0].sparse.indices: index 0 is 3, past the accessor's count 3")
gl("accessor_sparse_index_float.gltf", sparse_gltf(sparse_part(1, index_type=5126), struct.pack("<f", 1)),
   "accessors[0].sparse.indices.componentType")
gl("accessor_sparse_count_over.gltf", sparse_gltf(sparse_part(4)), "accessors[0].sparse.count")
gl("accessor_sparse_indices_past_view.gltf", sparse_gltf(sparse_part(2, index_type=5125)),
   "accessors[0].sparse.indices: reads past the end of its bufferView")
gl("accessor_sparse_values_past_view.gltf", sparse_gltf(sparse_part(1), value_bytes=struct.pack("<2f", 0, 2)),
   "accessors[0].sparse.values: reads past the end of its bufferView")
gl("accessor_sparse_view_missing.gltf", sparse_gltf(sparse_part(1, value_view=9)),
   "accessors[0].sparse.values: bufferView 9 does not exist")
# The fuzz finding's shape again, now with a sparse part: 16 million zeros backed by one substitution.
gl("accessor_sparse_no_view_huge.gltf", sparse_gltf(sparse_part(1), bufferView=None, count=15999999),
   "accessors[0].count: 15999999 elements without a bufferView")
# No bufferView: 16 million zeros claimed by a 400-byte file (a fuzz finding).
gl("accessor_no_buffer_view.gltf",
   with_("accessors", [{"componentType": 5126, "count": 15999999, "type": "VEC3"}]), "has no bufferView")
gl("accessor_view_missing.gltf",
   with_("accessors", [{"bufferView": 5, "componentType": 5126, "count": 3, "type": "VEC3"}]), "bufferView 5")
gl("view_past_buffer.gltf", with_("bufferViews", [{"buffer": 0, "byteLength": 1000}]), "past the end")
gl("view_offset_past_buffer.gltf", with_("bufferViews", [{"buffer": 0, "byteOffset": 4096, "byteLength": 36}]),
   "past the end")
gl("view_stride_huge.gltf", with_("bufferViews", [{"buffer": 0, "byteLength": 36, "byteStride": 4096}]),
   "byteStride")
gl("view_buffer_missing.gltf", with_("bufferViews", [{"buffer": 3, "byteLength": 36}]), "buffer")
gl("buffer_bad_base64.gltf",
   with_("buffers", [{"byteLength": 36, "uri": "data:application/octet-stream;base64,@@@@not*base64!!"}]), "buffer")
gl("buffer_base64_short.gltf", with_("buffers", [{"byteLength": 36, "uri": b64(TRI[:12])}]), "buffer")
gl("buffer_traversal.gltf", with_("buffers", [{"byteLength": 36, "uri": "../../../etc/passwd"}]), "buffers[0].uri")
gl("buffer_absolute.gltf", with_("buffers", [{"byteLength": 36, "uri": "/etc/passwd"}]), "buffers[0].uri")
gl("buffer_scheme.gltf", with_("buffers", [{"byteLength": 36, "uri": "http://example.com/a.bin"}]), "buffers[0].uri")
gl("buffer_percent_traversal.gltf", with_("buffers", [{"byteLength": 36, "uri": "%2e%2e/%2e%2e/etc/passwd"}]),
   "buffers[0].uri")
gl("buffer_missing_file.gltf", with_("buffers", [{"byteLength": 36, "uri": "no_such.bin"}]), "buffers[0].uri")
gl("buffer_length_string.gltf", with_("buffers", [{"byteLength": "36", "uri": b64(TRI)}]),
   "buffers[0].byteLength: expected a non-negative integer")
gl("image_traversal.gltf", gltf(images=[{"uri": "../../secret.png"}]), "images[0].uri")
gl("required_extension.gltf", gltf(extensionsRequired=["KHR_draco_mesh_compression"]), "KHR_draco_mesh_compression")
gl("extensions_used_number.gltf", gltf(extensionsUsed=[5]), "extensionsUsed[0]: expected a string")
gl("extension_not_object.gltf", gltf(extensions={"KHR_lights_punctual": "lights"}),
   "extensions.KHR_lights_punctual: expected an object")
gl("material_pbr_array.gltf", gltf(materials=[{"pbrMetallicRoughness": ["not an object"]}]),
   "materials[0].pbrMetallicRoughness: expected an object")
gl("material_factor_string.gltf", gltf(materials=[{"pbrMetallicRoughness": {"baseColorFactor": "red"}}]),
   "materials[0].pbrMetallicRoughness.baseColorFactor: expected an array")
gl("material_double_sided_string.gltf", gltf(materials=[{"doubleSided": "yes"}]), "materials[0].doubleSided")
gl("material_texture_index_negative.gltf",
   gltf(materials=[{"pbrMetallicRoughness": {"baseColorTexture": {"index": -1}}}]),
   "materials[0].pbrMetallicRoughness.baseColorTexture.index")
gl("material_not_object.gltf", gltf(materials=["red"]), "materials[0]: expected an object")
gl("material_index_missing.gltf", with_("meshes", [{"primitives": [{"attributes": {"POSITION": 0}, "material": 3}]}]),
   "material")
gl("name_number.gltf", with_("nodes", [{"mesh": 0, "name": 42}]), "nodes[0].name: expected a string")
gl("camera_not_object.gltf", gltf(cameras=[1]), "cameras[0]: expected an object")
gl("camera_ortho_ymag_zero.gltf",
   gltf(cameras=[{"type": "orthographic", "orthographic": {"xmag": 1, "ymag": 0, "znear": 0, "zfar": 10}}],
        nodes=[{"mesh": 0}, {"camera": 0, "translation": [0, 0, 5]}], scenes=[{"nodes": [0, 1]}]),
   "cameras[0].orthographic.ymag")
gl("camera_ortho_zfar_before_znear.gltf",
   gltf(cameras=[{"type": "orthographic", "orthographic": {"xmag": 1, "ymag": 1, "znear": 5, "zfar": 1}}],
        nodes=[{"mesh": 0}, {"camera": 0, "translation": [0, 0, 5]}], scenes=[{"nodes": [0, 1]}]),
   "cameras[0].orthographic.zfar")
gl("camera_yfov_string.gltf", gltf(cameras=[{"type": "perspective", "perspective": {"yfov": "wide", "znear": 0.1}}]),
   "cameras[0].perspective.yfov")
gl("nan_position.gltf",
   gltf(buffers=[{"byteLength": 36, "uri": b64(struct.pack("<9f", float("nan"), 0, 0, 1, 0, 0, 0, 1, 0))}]),
   "finite")
gl("light_unknown_type.gltf",
   gltf(extensionsUsed=["KHR_lights_punctual"],
        extensions={"KHR_lights_punctual": {"lights": [{"type": "laser"}]}}), "laser")

# The assimp test models' glTF files with fields of the wrong JSON type (BSD-3-Clause, see
# README.md); their buffer and image are not needed: the type check refuses the files first.
ASSIMP = "/usr/share/assimp/models/glTF2/wrongTypes/"
for name, fragment in [("badArray.gltf", "meshes[0].primitives: expected an array"),
                       ("badObject.gltf", "materials[0].pbrMetallicRoughness: expected an object"),
                       ("badNumber.gltf", "materials[0].normalTexture.scale: expected a number"),
                       ("badString.gltf", "scenes[0].name: expected a string"),
                       ("badUint.gltf", "materials[0].pbrMetallicRoughness.baseColorTexture.index"),
                       ("badExtension.gltf", "extensions.KHR_texture_transform: expected an object")]:
    src = ASSIMP + name
    if os.path.exists(src):
        with open(src, "rb") as f:
            data = f.read()
    else:
        with open(os.path.join(HERE, "gltf/wrongTypes", name), "rb") as f:
            data = f.read()
    put("gltf/wrongTypes/" + name, data, RENDER, 2, fragment)


# GLB containers.
def glb(json_text, bin_data=None, length=None, json_length=None, magic=b"glTF", version=2, bin_length=None):
    j = json_text.encode()
    while len(j) % 4:
        j += b" "
    body = struct.pack("<I", len(j) if json_length is None else json_length) + b"JSON" + j
    if bin_data is not None:
        b = bin_data
        while len(b) % 4:
            b += b"\0"
        body += struct.pack("<I", len(b) if bin_length is None else bin_length) + b"BIN\0" + b
    total = 12 + len(body)
    return magic + struct.pack("<II", version, total if length is None else length) + body


GLB_DOC = json.loads(gltf())
GLB_DOC["buffers"] = [{"byteLength": len(TRI)}]
GLB_JSON = json.dumps(GLB_DOC)
put(L + "ok.glb", glb(GLB_JSON, TRI), None, 0, "")
gl("glb_empty.glb", b"", "binary glTF")
gl("glb_bad_magic.glb", glb(GLB_JSON, TRI, magic=b"gLTF"), "magic")
gl("glb_version_1.glb", glb(GLB_JSON, TRI, version=1), "version 1")
gl("glb_header_only.glb", b"glTF" + struct.pack("<II", 2, 12), "binary glTF")
gl("glb_length_past_file.glb", glb(GLB_JSON, TRI, length=1 << 30), "length")
gl("glb_json_chunk_past_file.glb", glb(GLB_JSON, TRI, json_length=1 << 20), "JSON chunk")
gl("glb_json_chunk_huge.glb", glb(GLB_JSON, TRI, json_length=0xFFFFFFF0), "JSON chunk")
gl("glb_bin_chunk_past_file.glb", glb(GLB_JSON, TRI, bin_length=1 << 20), "BIN")
gl("glb_bin_chunk_huge.glb", glb(GLB_JSON, TRI, bin_length=0xFFFFFFF0), "BIN")
gl("glb_truncated.glb", glb(GLB_JSON, TRI)[:-10], "length")
gl("glb_json_garbage.glb", glb("{not json", TRI), "invalid JSON")
gl("glb_no_bin.glb", glb(GLB_JSON), "BIN chunk")

# ---- OBJ and MTL -----------------------------------------------------------------------------

O = "obj/"
QUAD = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"


def ob(name, text, fragment, code=2):
    put(O + name, text, RENDER, code, fragment)


ob("index_zero.obj", QUAD + "f 0 1 2\n", "line 5: f index '0' is not a valid index")
ob("index_past_end.obj", QUAD + "f 1 2 5\n", "vertex index 5 does not exist")
ob("index_far_past_end.obj", QUAD + "f 1 2 2000000000\n", "does not exist")
ob("index_negative_before_start.obj", QUAD + "f -1 -2 -9\n", "vertex index")
ob("index_int_overflow.obj", QUAD + "f 1 2 99999999999999999999\n", "index '99999999999999999999' is not a valid index")
ob("normal_past_end.obj", QUAD + "vn 0 0 1\nf 1//1 2//1 3//4\n", "normal index 4 does not exist")
ob("normal_negative_before_start.obj", QUAD + "vn 0 0 1\nf 1//-5 2//1 3//1\n", "normal")
ob("nan_vertex.obj", "v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "line 1: v value 'nan' is not a finite number")
ob("huge_vertex.obj", "v 1e30 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "huge coordinate")
ob("inf_normal.obj", QUAD + "vn inf 0 1\nf 1//1 2//1 3//1\n", "line 5: vn value 'inf' is not a finite number")
# Dropped faces are said once, naming what was dropped; the rest renders.
ob("one_vertex_face.obj", QUAD + "f 1\nf 1 2 3\n", "1 faces with fewer than 3 vertices were skipped (the first at line 5)", 0)
ob("two_vertex_face.obj", QUAD + "f 1 2 3\nf 1 2\nf 2 3\nf 1 2 3\n", "2 faces with fewer than 3 vertices were skipped (the first at line 6)", 0)
ob("lines_only.obj", QUAD + "l 1 2 3\nf 1 2 3\n", "lines and points", 0)
# 100 000-corner faces with integer coordinates (exact in the loader's floats): a square whose
# sides carry 25 000 corners each (collinear corners are convex: fanned), and the same square with
# its left side pushed in to the centre (concave: too many corners to ear-clip, refused).
N = 25000
square = [(x, 0) for x in range(N)] + [(N, y) for y in range(N)] + [(N - x, N) for x in range(N)] + \
         [(0, N - y) for y in range(N)]
half = N // 2
notched = square[:3 * N] + [(x, N - x) for x in range(0, half)] + [(half - x, half - x) for x in range(0, half)]
assert len(notched) == 4 * N


def face_file(points):
    return "".join("v %d %d 0\n" % p for p in points) + "f " + " ".join(str(i + 1) for i in range(len(points))) + "\n"


ob("face_100k_convex.obj", face_file(square), "line 100001: a face of 100000 corners; at most 255")
ob("face_100k_concave.obj", face_file(notched), "line 100001: a face of 100000 corners; at most 255")
# The issue's concave ring (66 corners) and the largest faces tinyobjloader can hold: drawn.
import math
ring66 = [(math.cos(2 * math.pi * i / 66) * (1 if i < 50 else 0.3), math.sin(2 * math.pi * i / 66) * (1 if i < 50 else 0.3))
          for i in range(66)]
ob("face_66_concave_ring.obj", "".join("v %.6f %.6f 0\n" % p for p in ring66) + "f " + " ".join(str(i + 1) for i in range(66)) + "\n", "", 0)
star255 = [((1 if i % 2 else 0.5) * math.cos(2 * math.pi * i / 255), (1 if i % 2 else 0.5) * math.sin(2 * math.pi * i / 255)) for i in range(255)]
ob("face_255_concave_star.obj", "".join("v %.6f %.6f 0\n" % p for p in star255) + "f " + " ".join(str(i + 1) for i in range(255)) + "\n", "", 0)
ob("face_256.obj", "".join("v %d %d 0\n" % p for p in square[::len(square) // 256][:256]) + "f " + " ".join(str(i + 1) for i in range(256)) + "\n",
   "a face of 256 corners; at most 255")
ob("mtllib_traversal.obj", "mtllib ../../../etc/passwd\n" + QUAD + "f 1 2 3\n", "mtllib")
ob("mtllib_absolute.obj", "mtllib /etc/passwd\n" + QUAD + "f 1 2 3\n", "mtllib")
ob("mtllib_scheme.obj", "mtllib file:///etc/passwd\n" + QUAD + "f 1 2 3\n", "mtllib")
ob("mtllib_missing.obj", "mtllib no_such.mtl\n" + QUAD + "f 1 2 3\n", "no_such.mtl", 0)
# The fuzzers' slow input named 158 libraries, each a walk of the file system: at most 64 names.
ob("mtllib_many_names.obj", "".join("mtllib m%d.mtl\n" % i for i in range(65)) + QUAD + "f 1 2 3\n",
   "more than 64 material library names")
put(O + "bad_kd.mtl", "newmtl red\nKd -1 0 0\n", None, 0, "")
ob("mtl_negative_kd.obj", "mtllib bad_kd.mtl\nusemtl red\n" + QUAD + "f 1 2 3\n", "Kd")
put(O + "bad_ns.mtl", "newmtl shiny\nNs 1e9\n", None, 0, "")
ob("mtl_huge_ns.obj", "mtllib bad_ns.mtl\nusemtl shiny\n" + QUAD + "f 1 2 3\n", "Ns")
put(O + "nan_ka.mtl", "newmtl n\nKa nan 0 0\n", None, 0, "")
ob("mtl_nan_ka.obj", "mtllib nan_ka.mtl\nusemtl n\n" + QUAD + "f 1 2 3\n", "Ka value 'nan' is not a finite number")
ob("binary_garbage.obj", bytes(range(256)) * 16, "")

# ---- PNG, as glint diff reads it ---------------------------------------------------------------

P = "png/"


def chunk(tag, data, crc=None):
    c = zlib.crc32(tag + data) & 0xFFFFFFFF if crc is None else crc
    return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", c)


SIG = b"\x89PNG\r\n\x1a\n"


def ihdr(w, h, depth=8, ctype=6, interlace=0):
    return chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, depth, ctype, 0, 0, interlace))


def png(w, h, ctype=6, depth=8, raw=None, extra=b"", idat=None):
    channels = {0: 1, 2: 3, 4: 2, 6: 4}[ctype]
    if raw is None:
        raw = b"".join(b"\0" + bytes(w * channels * depth // 8) for _ in range(h))
    data = zlib.compress(raw) if idat is None else idat
    return SIG + ihdr(w, h, depth, ctype) + extra + chunk(b"IDAT", data) + chunk(b"IEND", b"")


put(P + "ok16.png", png(16, 16), None, 0, "")


def pn(name, data, fragment, code=4):
    put(P + name, data, DIFF_PNG, code, fragment)


pn("empty.png", b"", "unsupported image format")
pn("signature_only.png", SIG, "IHDR")
pn("bad_signature.png", b"\x89PNX\r\n\x1a\n" + png(16, 16)[8:], "unsupported image format")
good = png(16, 16)
pn("ihdr_bad_crc.png", SIG + chunk(b"IHDR", struct.pack(">IIBBBBB", 16, 16, 8, 6, 0, 0, 0), crc=0) + good[33:],
   "invalid PNG")
idat_at = good.index(b"IDAT") - 4
pn("idat_bad_crc.png", good[:-12 - 4] + b"\0\0\0\0" + good[-12:], "invalid PNG")
pn("idat_truncated.png", good[:idat_at + 20], "invalid PNG")
pn("no_iend.png", good[:-12], "invalid PNG")
pn("idat_garbage.png", png(16, 16, idat=b"\x78\x9c" + b"\xff" * 40), "invalid PNG")
pn("idat_short.png", png(16, 16, raw=b"\0" * 100), "invalid PNG")
pn("zero_width.png", SIG + ihdr(0, 16) + good[33:], "zero width")
pn("huge_ihdr_tiny_file.png", SIG + ihdr(1000000, 1000000) + good[33:], "too large")
pn("huge_ihdr_32769.png", SIG + ihdr(32769, 1) + good[33:], "too large")
pn("huge_ihdr_pixels.png", SIG + ihdr(32768, 32768) + good[33:], "too large")
pn("width_2_31.png", SIG + ihdr(2 ** 31, 1) + good[33:], "too large")
pn("bit_depth_7.png", SIG + ihdr(16, 16, depth=7) + good[33:], "invalid PNG")
pn("color_type_5.png", SIG + ihdr(16, 16, ctype=5) + good[33:], "invalid PNG")
pn("interlace_2.png", SIG + ihdr(16, 16, interlace=2) + good[33:], "invalid PNG")
pn("palette_without_plte.png", png(16, 16, ctype=3 if False else 6)[:8] +
   chunk(b"IHDR", struct.pack(">IIBBBBB", 16, 16, 8, 3, 0, 0, 0)) + chunk(b"IDAT", zlib.compress(b"\0" * 17 * 16)) +
   chunk(b"IEND", b""), "invalid PNG")
pn("chunk_length_huge.png", SIG + ihdr(16, 16) + struct.pack(">I", 0x7FFFFFF0) + b"tEXt" + b"x" * 20, "invalid PNG")
pn("first_chunk_not_ihdr.png", SIG + chunk(b"tEXt", b"a\0b") + good[8:], "IHDR")
# F3: a legal but large image (16384 x 8192, 2^27 pixels, 2 GiB as float RGBA) in a 130 KB file,
# against a 16x16 one: the sizes differ by the headers, so diff answers 3 without decoding.
w, h = 16384, 8192
co = zlib.compressobj(9)
row = b"\0" * (w + 1)
compressed = b"".join(co.compress(row) for _ in range(h)) + co.flush()
put(P + "large_16384x8192.png", SIG + ihdr(w, h, ctype=0) + chunk(b"IDAT", compressed) + chunk(b"IEND", b""),
    DIFF_PNG, 3, "sizes differ")

# ---- glTF textures: images are untrusted too --------------------------------------------------
# A textured triangle whose baseColorTexture reads images[0]; each file breaks one thing. The
# size limits are the texture limits of docs/scene-format.md (8192 per side, 2^24 pixels).

UV = struct.pack("<6f", 0, 0, 1, 0, 0, 1)


def textured(image=None, texture=None, sampler=None, material=None, uv=None, **parts):
    data = TRI + UV
    doc = json.loads(gltf(
        meshes=[{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1}, "material": 0}]}],
        accessors=[{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                    "min": [0, 0, 0], "max": [1, 1, 0]},
                   uv or {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC2"}],
        bufferViews=[{"buffer": 0, "byteLength": len(TRI)},
                     {"buffer": 0, "byteOffset": len(TRI), "byteLength": len(UV)}],
        buffers=[{"byteLength": len(data), "uri": b64(data)}]))
    doc["materials"] = [material or {"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}]
    doc["textures"] = [texture or {"source": 0}]
    doc["images"] = [image or {"uri": b64(png(2, 2))}]
    if sampler is not None:
        doc["samplers"] = [sampler]
        doc["textures"][0]["sampler"] = 0
    doc.update(parts)
    return json.dumps(doc)


def png_uri(data):
    import base64
    return "data:image/png;base64," + base64.b64encode(data).decode()


gl("texture_ok.gltf", textured(), "", code=0)
gl("texture_png_huge_ihdr.gltf", textured(image={"uri": png_uri(SIG + ihdr(100000, 100000) + png(1, 1)[33:])}),
   "images[0]: image is 100000x100000")
gl("texture_png_too_many_pixels.gltf", textured(image={"uri": png_uri(SIG + ihdr(8192, 4096) + png(1, 1)[33:])}),
   "images[0]: image is 8192x4096")
gl("texture_png_corrupt.gltf", textured(image={"uri": png_uri(png(4, 4, idat=b"\x78\x9c" + b"\xff" * 40))}),
   "images[0]: invalid PNG")
gl("texture_png_truncated.gltf", textured(image={"uri": png_uri(png(4, 4)[:40])}), "images[0]")
gl("texture_not_an_image.gltf", textured(image={"uri": png_uri(b"GIF89a not a texture")}),
   "images[0]: unsupported image format")
gl("texture_jpeg_huge.gltf",
   textured(image={"uri": png_uri(b"\xff\xd8\xff\xc0\x00\x11\x08\xff\xff\xff\xff\x03" + b"\x00" * 9 + b"\xff\xd9")}),
   "images[0]: image is 65535x65535")
gl("texture_jpeg_no_frame.gltf", textured(image={"uri": png_uri(b"\xff\xd8\xff\xd9")}),
   "images[0]: invalid JPEG")
gl("texture_missing_file.gltf", textured(image={"uri": "no_such_texture.png"}),
   "images[0]: cannot open \"no_such_texture.png\"")
gl("texture_image_view_past_buffer.gltf",
   textured(image={"bufferView": 2, "mimeType": "image/png"},
            bufferViews=[{"buffer": 0, "byteLength": len(TRI)},
                         {"buffer": 0, "byteOffset": len(TRI), "byteLength": len(UV)},
                         {"buffer": 0, "byteOffset": 40, "byteLength": 100000}]),
   "images[0]")
gl("texture_index_missing.gltf",
   textured(material={"pbrMetallicRoughness": {"baseColorTexture": {"index": 7}}}),
   "materials[0].pbrMetallicRoughness.baseColorTexture.index: texture 7 does not exist")
gl("texture_source_missing.gltf", textured(texture={"source": 3}), "textures[0].source: image 3 does not exist")
gl("texture_sampler_wrap_bad.gltf", textured(sampler={"wrapS": 1234}), "samplers[0].wrapS")
gl("texture_sampler_filter_bad.gltf", textured(sampler={"minFilter": 1}), "samplers[0].minFilter")
gl("texture_texcoord_vec3.gltf",
   textured(uv={"bufferView": 1, "componentType": 5126, "count": 2, "type": "VEC3"}),
   "attributes.TEXCOORD_0")
gl("texture_texcoord_not_normalized.gltf",
   textured(uv={"bufferView": 1, "componentType": 5121, "count": 3, "type": "VEC2"}),
   "TEXCOORD_0")
gl("texture_transform_nan_string.gltf",
   textured(material={"pbrMetallicRoughness": {"baseColorTexture": {
       "index": 0, "extensions": {"KHR_texture_transform": {"offset": [0, "x"]}}}}}),
   "KHR_texture_transform.offset")
gl("material_alpha_mode_bad.gltf", textured(material={"alphaMode": "SOMETIMES"}), "materials[0].alphaMode")
gl("material_blend_warns.gltf", textured(material={"alphaMode": "BLEND", "name": "glass"}),
   "alphaMode BLEND is drawn opaque", code=0)

# ---- PFM ---------------------------------------------------------------------------------------

F = "pfm/"
put(F + "ok4.pfm", b"PF\n4 4\n-1.0\n" + bytes(4 * 4 * 12), None, 0, "")


def pf(name, data, fragment, code=4):
    put(F + name, data, DIFF_PFM, code, fragment)


pf("empty.pfm", b"", "unsupported image format")
pf("only_magic.pfm", b"PF", "invalid PFM header")
pf("negative_width.pfm", b"PF\n-4 4\n-1.0\n" + bytes(192), "invalid PFM header")
pf("negative_height.pfm", b"PF\n4 -4\n-1.0\n" + bytes(192), "invalid PFM header")
pf("zero_size.pfm", b"PF\n0 0\n-1.0\n", "zero width")
pf("huge_size.pfm", b"PF\n100000 100000\n-1.0\n" + bytes(12), "too large")
pf("huge_pixels.pfm", b"PF\n20000 20000\n-1.0\n" + bytes(12), "too large")
pf("ten_digits.pfm", b"PF\n4294967296 1\n-1.0\n" + bytes(12), "invalid PFM header")
pf("short_data.pfm", b"PF\n4 4\n-1.0\n" + bytes(100), "PFM pixel data is 100 bytes, expected 192")
pf("long_data.pfm", b"PF\n4 4\n-1.0\n" + bytes(200), "PFM pixel data is 200 bytes, expected 192")
pf("no_data.pfm", b"PF\n4 4\n-1.0\n", "PFM pixel data is 0 bytes")
pf("scale_zero.pfm", b"PF\n4 4\n0\n" + bytes(192), "scale")
pf("scale_nan.pfm", b"PF\n4 4\nnan\n" + bytes(192), "scale")
pf("scale_missing.pfm", b"PF\n4 4\n", "scale")
pf("no_whitespace.pfm", b"PF4 4 -1.0\n" + bytes(192), "invalid PFM header")
pf("gray_short.pfm", b"Pf\n4 4\n-1.0\n" + bytes(63), "expected 64")
pf("header_padding.pfm", b"PF" + b" " * 5000 + b"4 4\n-1.0\n" + bytes(192), "invalid PFM header")
# F3 for PFM: a header that declares 16384 x 8192 against a 4x4 image: sizes differ from the
# headers, before the (short) data is even looked at.
put(F + "large_declared.pfm", b"PF\n16384 8192\n-1.0\n" + bytes(12), DIFF_PFM, 3, "sizes differ")

# ---- EXR, as glint diff reads it ----------------------------------------------------------------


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


E = "exr/"
put(E + "ok4.exr", exr(4, 4), None, 0, "")


def ex(name, data, fragment, code=4):
    put(E + name, data, DIFF_EXR, code, fragment)


good_exr = exr(4, 4)
ex("truncated_pixels.exr", good_exr[:-40], "invalid EXR file")
ex("truncated_header.exr", good_exr[:60], "invalid EXR header")
ex("magic_only.exr", good_exr[:4], "invalid EXR header")
ex("huge_data_window.exr", exr(4, 4, window=(0, 0, 99999, 99999)), "too large")
ex("window_overflow.exr", exr(4, 4, window=(-2 ** 31, 0, 2 ** 31 - 1, 0)), "too large")
ex("window_inverted.exr", exr(4, 4, window=(3, 0, 0, 3)), "zero width")
ex("no_data_window.exr", exr(4, 4, skip=(b"dataWindow",)), "no dataWindow")
ex("attribute_size_huge.exr", good_exr[:8] + b"channels\0chlist\0" + struct.pack("<i", 0x7FFFFFFF) + good_exr[40:],
   "past the end of the header")
ex("version_3.exr", exr(4, 4, version=3), "version 3")
ex("offsets_past_end.exr", good_exr[:good_exr.index(struct.pack("<ii", 0, 32))] + b"\xff" * 8, "invalid EXR file")
ex("no_colour_channel.exr", exr(4, 4, channels=(("Z", 2),)), "no R, G, B or Y channel")
ex("uint_channel.exr", exr(4, 4, channels=(("R", 0),)), "uint")
# F3 for EXR: a legal header declaring 16384 x 8192 with no pixels, against a 4x4 image: the sizes
# differ by the headers, so diff answers 3 without decoding.
put(E + "large_declared.exr", exr(16384, 8192, window=(0, 0, 16383, 8191)), DIFF_EXR, 3, "sizes differ")
# The fuzzers' finding: the same file against itself. The sizes agree, so it is decoded; its 331
# bytes cannot hold the 8192 chunk offsets, which is checked before the 2 GiB image is allocated.
rows.append((E + "large_declared.exr", "diff {file} {file}", 4, "cannot hold their offset table"))

# ---- the table -----------------------------------------------------------------------------------

with open(os.path.join(HERE, "table.tsv"), "w") as f:
    f.write("# file\tcommand ({file}, {out}, {dir} = this folder)\texit\tmessage fragment\n")
    for rel, cmd, code, fragment in rows:
        f.write("%s\t%s\t%d\t%s\n" % (rel, cmd, code, fragment))
print("wrote %d files in the table" % len(rows))
