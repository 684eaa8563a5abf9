#!/usr/bin/env python3
"""Writes the fuzz targets' seed corpus (tests/fuzz/corpus/<target>/): small valid inputs of each format, made
here byte by byte, from which libFuzzer mutates. Run it again after changing it; the files are committed. The
corpus folders also hold regression_* files: inputs the fuzzers found (a crash or a hang, since fixed), kept as
they were found, and not written by this script."""
import os
import struct
import zlib

here = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus")


def put(target, name, data):
    d = os.path.join(here, target)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


def pcd_header(fields, size, typ, count, w, h, data):
    return (f"# .PCD v0.7\nVERSION 0.7\nFIELDS {fields}\nSIZE {size}\nTYPE {typ}\nCOUNT {count}\nWIDTH {w}\n"
            f"HEIGHT {h}\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS {w * h}\nDATA {data}\n")


# PCD: ascii, binary organized with colour and a missing point, binary_compressed (literal-only LZF).
put("pcd", "ascii.pcd", pcd_header("x y z", "4 4 4", "F F F", "1 1 1", 3, 1, "ascii") + "0 0 1\n0.1 0 1\n0 0.1 1.2\n")
pts = [(0.0, 0.0, 1.0), (0.01, 0.0, 1.0), (float("nan"),) * 3, (0.01, 0.01, 1.01)]
body = b"".join(struct.pack("<fffI", *p, 0x00FF8040) for p in pts)
put("pcd", "binary.pcd", pcd_header("x y z rgb", "4 4 4 4", "F F F U", "1 1 1 1", 2, 2, "binary").encode() + body)
soa = b"".join(struct.pack("<" + "f" * 4, *[p[a] for p in pts]) for a in range(3))
lzf = b"".join(bytes([len(soa[i:i + 32]) - 1]) + soa[i:i + 32] for i in range(0, len(soa), 32))
put("pcd", "compressed.pcd", pcd_header("x y z", "4 4 4", "F F F", "1 1 1", 2, 2, "binary_compressed").encode()
    + struct.pack("<II", len(lzf), len(soa)) + lzf)

# PLY: ascii points with colour, a binary mesh (vertices and one face).
put("ply", "ascii.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
    "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n0 0 1 255 0 0\n1 0 1 0 255 0\n"
    "0 1 1 0 0 255\n")
verts = b"".join(struct.pack("<fff", *v) for v in [(0, 0, 1), (1, 0, 1), (0, 1, 1)])
put("ply", "mesh.ply", b"ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
    b"property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n" + verts
    + struct.pack("<Biii", 3, 0, 1, 2))


# RGB-D: a 16-bit grey PNG and a 16-bit PGM, 4 x 3 millimetres, one pixel missing (0).
def png16(w, h, px):
    raw = b"".join(b"\x00" + b"".join(struct.pack(">H", px[y * w + x]) for x in range(w)) for y in range(h))
    chunk = lambda t, d: struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d) & 0xFFFFFFFF)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 16, 0, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


depth = [1000, 1010, 0, 1030, 1000, 1005, 1010, 1015, 990, 995, 1000, 1005]
put("rgbd", "depth.png", png16(4, 3, depth))
put("rgbd", "depth.pgm", b"P5\n4 3\n65535\n" + b"".join(struct.pack(">H", d) for d in depth))

# glTF: one triangle, its buffer embedded as a data URI, with a material.
import base64
buf = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0) + struct.pack("<3H", 0, 1, 2) + b"\x00\x00"
uri = "data:application/octet-stream;base64," + base64.b64encode(buf).decode()
put("gltf", "triangle.gltf", '{"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],'
    '"meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1,"material":0}]}],'
    '"materials":[{"pbrMetallicRoughness":{"baseColorFactor":[1,0.5,0.2,1]}}],'
    '"buffers":[{"byteLength":%d,"uri":"%s"}],'
    '"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":6}],'
    '"accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]},'
    '{"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"}]}' % (len(buf), uri))


# The detector: byte 0 the organized width (0: unorganized), byte 1 the builder and mu, then int16 millimetres.
def cloud(width, mode, points):
    return bytes([width, mode]) + b"".join(struct.pack("<hhh", *p) for p in points)


plane = [(x * 10, y * 10, 1500) for y in range(8) for x in range(16)]
put("detect", "organized_plane", cloud(16, 1, plane))
corner = [(x * 20, 0, 1000 + z * 20) for x in range(10) for z in range(10)] + \
         [(0, y * 20, 1000 + z * 20) for y in range(1, 10) for z in range(10)]
put("detect", "unorganized_corner", cloud(0, 3, corner))
put("detect", "tiny_vccs", cloud(0, 0, plane[:40]))
