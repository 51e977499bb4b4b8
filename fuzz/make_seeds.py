#!/usr/bin/env python3
"""Writes the seed corpora of the fuzz targets into OUT/<target>/ (standard library only).

  fuzz_graph_loader  pipelines/**/*.yaml and tests/fixtures/pipelines/**/*.yaml, plus a few
                     "#!set"/"#!var" variants
  fuzz_pcd_reader    small PCD files: ascii, binary and binary_compressed (LZF literal runs),
                     xyz / xyzrgb / xyzrgba, organized and not
  fuzz_rgbd_readers  mode byte + tests/fixtures/io PNGs (colour, 16-bit depth, masks), generated
                     8x6 PNGs, pose lines, 4x4 matrices, TUM lists, slambook pose files
  fuzz_model_store   mode byte + a knn state stream, an mlp state stream, a model store directory
  fuzz_dataset       index.jsonl lines (good, escaping, hostile sizes) @@ a PCD @@ PNGs
  fuzz_yaml_includes main.yaml @@ a.yaml @@ b.yaml with anchors, aliases and includes
Usage: fuzz/make_seeds.py OUT
"""
import glob
import json
import os
import struct
import sys
import zlib

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = sys.argv[1]


def put(target, name, data):
    d = os.path.join(OUT, target)
    os.makedirs(d, exist_ok=True)
    if isinstance(data, str):
        data = data.encode()
    with open(os.path.join(d, name), "wb") as f:
        f.write(data)


# --- graph loader
for pattern in ("pipelines/**/*.yaml", "tests/fixtures/pipelines/**/*.yaml"):
    for path in sorted(glob.glob(os.path.join(ROOT, pattern), recursive=True)):
        text = open(path, "rb").read()
        name = os.path.relpath(path, ROOT).replace("/", "_")
        put("fuzz_graph_loader", name, text)
demo = os.path.join(ROOT, "pipelines", "demo.yaml")
if os.path.exists(demo):
    text = open(demo).read()
    put("fuzz_graph_loader", "demo_set", "#!set segment.min_points=50\n#!var scans=/nonexistent\n" + text)
put("fuzz_graph_loader", "testnodes",
    "pipeline: t\nvars: {n: 3}\nsources:\n  test: {type: test.counter, params: {count: ${n}}}\n"
    "nodes:\n  a: {type: test.scale, inputs: {x: source.value}, params: {factor: 2.0}}\n")

# --- PCD reader
def pcd(fields, rows, data, width=None, height=1):
    n = len(rows)
    width = n if width is None else width
    sizes = " ".join("4" for _ in fields)
    types = " ".join("U" if f in ("rgb", "rgba") and data != "ascii" else "F" for f in fields)
    head = ("# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS %s\nSIZE %s\nTYPE %s\nCOUNT %s\n"
            "WIDTH %d\nHEIGHT %d\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS %d\nDATA %s\n") % (
        " ".join(fields), sizes, types, " ".join("1" for _ in fields), width, height, n, data)
    if data == "ascii":
        body = "".join(" ".join(str(v) for v in r) + "\n" for r in rows).encode()
    else:
        def pack(f, v):
            return struct.pack("<I", v) if f in ("rgb", "rgba") else struct.pack("<f", v)
        if data == "binary":
            body = b"".join(b"".join(pack(f, v) for f, v in zip(fields, r)) for r in rows)
        else:  # binary_compressed: fields stored one after another (SoA), LZF literal runs
            raw = b"".join(b"".join(pack(f, r[i]) for r in rows) for i, f in enumerate(fields))
            lzf = b"".join(bytes([len(raw[i:i + 32]) - 1]) + raw[i:i + 32] for i in range(0, len(raw), 32))
            body = struct.pack("<II", len(lzf), len(raw)) + lzf
    return head.encode() + body


pts = [(0.1 * i, -0.2 * i, 1.0 + 0.01 * i) for i in range(6)]
rgb = [p + (0x00FF8040 + i,) for i, p in enumerate(pts)]
for data in ("ascii", "binary", "binary_compressed"):
    put("fuzz_pcd_reader", "xyz_" + data + ".pcd", pcd(["x", "y", "z"], pts, data))
    put("fuzz_pcd_reader", "xyzrgb_" + data + ".pcd", pcd(["x", "y", "z", "rgb"], rgb, data, width=3, height=2))
    put("fuzz_pcd_reader", "xyzrgba_" + data + ".pcd", pcd(["x", "y", "z", "rgba"], rgb, data))
put("fuzz_pcd_reader", "nan.pcd", pcd(["x", "y", "z"], [(float("nan"),) * 3, (1, 2, 3)], "ascii"))

# --- RGB-D readers (first byte: the mode, see fuzz_rgbd_readers.cpp)
def png(width, height, rows, bit_depth, colour_type):
    def chunk(kind, data):
        c = kind + data
        return struct.pack(">I", len(data)) + c + struct.pack(">I", zlib.crc32(c) & 0xFFFFFFFF)
    raw = b"".join(b"\x00" + r for r in rows)
    ihdr = struct.pack(">IIBBBBB", width, height, bit_depth, colour_type, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")


W, H = 8, 6
color = png(W, H, [bytes(v for u in range(W) for v in (20 * u, 30 * r, 40)) for r in range(H)], 8, 2)
depth = png(W, H, [b"".join(struct.pack(">H", 1000 + 10 * u) for u in range(W)) for r in range(H)], 16, 0)
grey = png(W, H, [bytes(30 * r for u in range(W)) for r in range(H)], 8, 0)
put("fuzz_rgbd_readers", "color.png", b"\x00" + color)
put("fuzz_rgbd_readers", "depth.png", b"\x01" + depth)
put("fuzz_rgbd_readers", "grey_as_depth.png", b"\x01" + grey)
put("fuzz_rgbd_readers", "pgm_depth", b"\x01" + b"P5\n4 2\n65535\n" + b"".join(struct.pack(">H", 500 * i) for i in range(8)))
for path in sorted(glob.glob(os.path.join(ROOT, "tests/fixtures/io/**/*.png"), recursive=True))[:12]:
    name = os.path.relpath(path, ROOT).replace("/", "_")
    mode = b"\x01" if "depth" in name else b"\x00"
    put("fuzz_rgbd_readers", name, mode + open(path, "rb").read())
put("fuzz_rgbd_readers", "poses", b"\x02# tx ty tz qx qy qz qw\n0 0 0 0 0 0 1\n1.5 -2 0.25 0 0.7071068 0 0.7071068\n\n1 2 3 0 0 0 0\n")
put("fuzz_rgbd_readers", "matrix", b"\x03" + b"1 0 0 0.5\n0 1 0 -1\n0 0 1 2\n0 0 0 1\n")
put("fuzz_rgbd_readers", "matrix_rot", b"\x03" + b"0 -1 0 0\n1 0 0 0\n0 0 1 0\n0 0 0 1\n")
put("fuzz_rgbd_readers", "tum", b"\x04" + b"# rgb\n1305031102.175304 rgb/1.png\n1305031102.211214 rgb/2.png\n\n@@\n"
    b"1305031102.160407 depth/1.png\n1305031102.226738 depth/2.png\n\n@@\n"
    b"1305031102.1700 1.3 0.6 1.6 0.65 0.61 -0.29 -0.33\n1305031102.2100 1.3 0.6 1.6 0.65 0.61 -0.29 -0.33\n")
put("fuzz_rgbd_readers", "slambook", b"\x05" + b"-0.22 0.09 1.39 -0.25 0.55 -0.69 0.39\n-0.22 0.09 1.39 0 0 0 1\n1 2 3 0 0 1 0\n")

# --- model store (first byte: the mode, see fuzz_model_store.cpp)
def bstr(s):
    s = s.encode() if isinstance(s, str) else s
    return struct.pack("<Q", len(s)) + s


def matrix(rows, cols):
    return struct.pack("<QQ", rows, cols) + b"".join(struct.pack("<f", 0.01 * (i + 1)) for i in range(rows * cols))


objects = [("mug", 2), ("ball", 1)]
layout = [2, 3]
manifest = {
    "format": "homesight-knn-models", "version": 1, "feature": "features.color_histogram",
    "feature_source": None, "layout": layout, "bins": 6, "metric": "squared_chord",
    "physical_threshold": 0.1, "viewing_angles": 6, "labels": [o for o, _ in objects], "model_count": 3,
    "objects": [{"label": o, "file": "objects/%04d.bin" % i, "examples": 4,
                 "models": [{"sample": "%s_%d" % (o, k), "threshold": 0.5, "angle": k, "distance": 1.0, "covered": 1}
                            for k in range(n)]} for i, (o, n) in enumerate(objects)]}
state = b"HSKNNST\x00" + struct.pack("<I", 1) + bstr(json.dumps(manifest)) + b"".join(matrix(n, 6) for _, n in objects)
put("fuzz_model_store", "knn_state", b"\x00" + state)
one = dict(manifest, objects=manifest["objects"][:1], labels=["mug"], model_count=2)
obj = b"HSKNNOB\x00" + struct.pack("<I", 1) + bstr("mug") + matrix(2, 6)
put("fuzz_model_store", "knn_directory", b"\x02" + json.dumps(one, indent=1).encode() + b"\n@@\n" + obj)

inputs, hidden, outputs = 4, 3, 2
mlp = b"HSMLP\x00\x00\x00" + struct.pack("<I", 1)
mlp += struct.pack("<Q", outputs) + bstr("mug") + bstr("ball")
mlp += struct.pack("<Q", 1) + bstr("features.color_histogram") + struct.pack("<i", inputs)
floats = lambda n, v: struct.pack("<Q", n) + b"".join(struct.pack("<f", v) for _ in range(n))
mlp += floats(inputs, 0.5) + floats(inputs, 2.0)
mlp += struct.pack("<Q", 1) + struct.pack("<iiiii", 0, 0, inputs, hidden, outputs)
mlp += floats(inputs * hidden + hidden + hidden * outputs + outputs, 0.1) + bstr('{"epochs":10}')
put("fuzz_model_store", "mlp_state", b"\x01" + mlp)

# --- io.dataset (index.jsonl @@ cloud/a.pcd @@ instance/a.png @@ class/a.png)
good_pcd = pcd(["x", "y", "z", "rgba"], rgb, "binary", width=3, height=2)
grey8 = png(3, 2, [bytes([0, 1, 2]), bytes([3, 4, 0])], 8, 0)
for name, line in [
        ("plain", {"id": "a", "cloud": "cloud/a.pcd", "width": 3, "height": 2}),
        ("labels", {"id": "a", "cloud": "cloud/a.pcd", "class": "class/a.png", "width": 3, "height": 2,
                    "camera_pose": [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]}),
        ("escape", {"id": "a", "cloud": "../outside.pcd"}),
        ("absolute", {"id": "a", "cloud": "/etc/passwd"}),
        ("directory", {"id": "a", "cloud": "cloud"}),
        ("device", {"id": "a", "cloud": "/dev/zero"})]:
    put("fuzz_dataset", name, json.dumps(line).encode() + b"\n@@\n" + good_pcd + b"\n@@\n\n@@\n" + grey8)
put("fuzz_dataset", "huge_header", json.dumps({"id": "a", "cloud": "cloud/a.pcd"}).encode() + b"\n@@\n" +
    b"VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 65536\nHEIGHT 65536\nPOINTS 0\nDATA binary\n")

# --- YAML aliases and includes (main.yaml @@ a.yaml @@ b.yaml)
head = "sources:\n  test: {type: test.counter}\n"
put("fuzz_yaml_includes", "aliases", "doc: &d [a, b]\nvars: {v: x}\n" + head + "nodes:\n  n: {type: test.noop, params: {}, inputs: {x: source.value}}\nextra: [*d, *d]\n@@\n@@\n")
put("fuzz_yaml_includes", "laughs", "x0: &x0 [l, l, l]\nx1: &x1 [*x0, *x0, *x0]\nx2: &x2 [*x1, *x1, *x1]\n" + head + "@@\n@@\n")
put("fuzz_yaml_includes", "includes", "include: [a.yaml, b.yaml]\n" + head + "@@\ninclude: b.yaml\nvars: {a: 1}\n@@\nvars: {b: \"${a}\"}\n")
put("fuzz_yaml_includes", "diamond", "include: [a.yaml, a.yaml]\n" + head + "@@\ninclude: [b.yaml, b.yaml]\n@@\ndoc: leaf\n")
put("fuzz_yaml_includes", "cycle", "include: a.yaml\n" + head + "@@\ninclude: main.yaml\n@@\n")
put("fuzz_yaml_includes", "special", "include: /dev/zero\n" + head + "@@\n@@\n")
