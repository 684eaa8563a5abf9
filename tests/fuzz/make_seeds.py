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
# The shapes the size checks bound and the header reader takes as PCL does: back-references (240 zero bytes, 20
# points, from a 1-byte literal, a short reference of 8 bytes and a long one of 231, LZF's 3 bytes for up to 264),
# fields of COUNT > 1, NaN as C writes it, a v0.5 header without WIDTH/HEIGHT (nor VERSION, SIZE and TYPE), a
# comment before the header.
zeros = b"\x00\x00" + b"\xc0\x00" + b"\xe0\xde\x00"
put("pcd", "compressed_backrefs.pcd", pcd_header("x y z", "4 4 4", "F F F", "1 1 1", 20, 1, "binary_compressed").encode()
    + struct.pack("<II", len(zeros), 240) + zeros)
put("pcd", "counts.pcd", pcd_header("x y z normal", "4 4 4 4", "F F F F", "1 1 1 3", 2, 1, "ascii")
    + "0 0 1 0 0 1\n0.1 0 1 0 1 0\n")
put("pcd", "nan_spellings.pcd", pcd_header("x y z", "4 4 4", "F F F", "1 1 1", 2, 2, "ascii")
    + "-nan -nan -nan\n0 0 1\nnan NaN +nan\n0.1 0 1\n")
put("pcd", "v05.pcd", "# .PCD v.5 - Point Cloud Data file format\nFIELDS x y z\nPOINTS 2\nDATA ascii\n0 0 1\n0.1 0 1\n")
put("pcd", "comment.pcd", "# " + "c" * 300 + "\n# arsurf up 0 0 1\n"
    + pcd_header("x y z", "4 4 4", "F F F", "1 1 1", 2, 1, "ascii") + "0 0 1\n0.1 0 1\n")

# PLY: ascii points with colour, a binary mesh (vertices and one face).
put("ply", "ascii.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
    "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n0 0 1 255 0 0\n1 0 1 0 255 0\n"
    "0 1 1 0 0 255\n")
verts = b"".join(struct.pack("<fff", *v) for v in [(0, 0, 1), (1, 0, 1), (0, 1, 1)])
put("ply", "mesh.ply", b"ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
    b"property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n" + verts
    + struct.pack("<Biii", 3, 0, 1, 2))
# A range grid after the vertices, sized by obj_info (2 x 2 cells, one empty), as PCL's writer makes organized
# clouds; long comment and obj_info lines; NaN vertices as C writes them.
put("ply", "range_grid.ply", b"ply\nformat binary_little_endian 1.0\nobj_info num_cols 2\nobj_info num_rows 2\n"
    b"element vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement range_grid 4\n"
    b"property list uchar int vertex_indices\nend_header\n" + verts
    + struct.pack("<BiBiBiB", 1, 0, 1, 1, 1, 2, 0))
put("ply", "comments_nan.ply", "ply\nformat ascii 1.0\ncomment " + "c" * 300 + "\nobj_info scanner " + "o" * 300
    + "\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 1\n-nan -nan -nan\n"
    "1 0 1\n")


# RGB-D: a 16-bit grey PNG and a 16-bit PGM, 4 x 3 millimetres, one pixel missing (0).
def png16(w, h, px):
    raw = b"".join(b"\x00" + b"".join(struct.pack(">H", px[y * w + x]) for x in range(w)) for y in range(h))
    chunk = lambda t, d: struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d) & 0xFFFFFFFF)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 16, 0, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


depth = [1000, 1010, 0, 1030, 1000, 1005, 1010, 1015, 990, 995, 1000, 1005]
put("rgbd", "depth.png", png16(4, 3, depth))
put("rgbd", "depth.pgm", b"P5\n4 3\n65535\n" + b"".join(struct.pack(">H", d) for d in depth))
# A TIFF in one uncompressed strip (its size from its tags, checked before decoding), and a PGM with a comment.
strip = b"".join(struct.pack("<H", d) for d in depth)
tags = [(256, 4, 4), (257, 4, 3), (258, 3, 16), (259, 3, 1), (262, 3, 1), (273, 4, 8), (277, 3, 1), (278, 4, 3),
        (279, 4, len(strip))]
ifd = struct.pack("<H", len(tags)) + b"".join(struct.pack("<HHII", t, k, 1, v) for t, k, v in tags) + b"\0" * 4
put("rgbd", "depth.tiff", b"II*\x00" + struct.pack("<I", 8 + len(strip)) + strip + ifd)
put("rgbd", "depth_comment.pgm", b"P5\n# depth in mm\n4 3\n65535\n" + b"".join(struct.pack(">H", d) for d in depth))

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


# glTF paths past the plain triangle, each from a model's JSON: a sparse accessor (from its view, and from zeros),
# quantized positions, a strip and a fan, a node tree drawing the mesh twice, a base colour texture (a 2 x 2 PNG).
def gltf_mesh(data, views, accessors, prim, nodes='[{"mesh":0}]', extra=""):
    return ('{"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":%s,"meshes":[{"primitives":[%s]}],'
            '"buffers":[{"byteLength":%d,"uri":"data:application/octet-stream;base64,%s"}],"bufferViews":%s,'
            '"accessors":%s%s}' % (nodes, prim, len(data), base64.b64encode(data).decode(), views, accessors, extra))


quad = (struct.pack("<12f", 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0) + struct.pack("<8H", 0, 1, 2, 0, 2, 3, 1, 3)
        + struct.pack("<6f", 5, 0, 0, 0, 7, 0))
quad_views = ('[{"buffer":0,"byteLength":48},{"buffer":0,"byteOffset":48,"byteLength":12},'
              '{"buffer":0,"byteOffset":60,"byteLength":4},{"buffer":0,"byteOffset":64,"byteLength":24}]')
sparse = '"sparse":{"count":2,"indices":{"bufferView":2,"componentType":5123},"values":{"bufferView":3}}'
for name, view in [("sparse.gltf", '"bufferView":0,'), ("sparse_zeros.gltf", "")]:
    put("gltf", name, gltf_mesh(quad, quad_views, '[{%s"componentType":5126,"count":4,"type":"VEC3",%s},'
                                '{"bufferView":1,"componentType":5123,"count":6,"type":"SCALAR"}]' % (view, sparse),
                                '{"attributes":{"POSITION":0},"indices":1}'))
shorts = struct.pack("<12h", 0, 0, 0, 0, 1000, 0, 0, 0, 0, 1000, 0, 0) + struct.pack("<12b", 0, 0, 127, 0, 0, 0, 127, 0, 0, 0, 127, 0)
put("gltf", "quantized.gltf", gltf_mesh(shorts, '[{"buffer":0,"byteLength":24,"byteStride":8},'
                                        '{"buffer":0,"byteOffset":24,"byteLength":12,"byteStride":4}]',
                                        '[{"bufferView":0,"componentType":5122,"count":3,"type":"VEC3"},'
                                        '{"bufferView":1,"componentType":5120,"normalized":true,"count":3,"type":"VEC3"}]',
                                        '{"attributes":{"POSITION":0,"NORMAL":1}}', nodes='[{"mesh":0,"scale":[0.001,0.001,0.001]}]',
                                        extra=',"extensionsRequired":["KHR_mesh_quantization"]'))
fan = struct.pack("<15f", 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, -1, 0, 0) + struct.pack("<6H", 0, 1, 2, 3, 4, 0)
for name, mode in [("strip.gltf", 5), ("fan.gltf", 6)]:
    put("gltf", name, gltf_mesh(fan, '[{"buffer":0,"byteLength":60},{"buffer":0,"byteOffset":60,"byteLength":12}]',
                                '[{"bufferView":0,"componentType":5126,"count":5,"type":"VEC3"},'
                                '{"bufferView":1,"componentType":5123,"count":6,"type":"SCALAR"}]',
                                '{"attributes":{"POSITION":0},"indices":1,"mode":%d}' % mode))
put("gltf", "tree.gltf", gltf_mesh(buf, '[{"buffer":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":6}]',
                                   '[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"},'
                                   '{"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"}]',
                                   '{"attributes":{"POSITION":0},"indices":1}',
                                   nodes='[{"children":[1,2],"translation":[0,1,0]},{"mesh":0},{"mesh":0,"scale":[2,2,2]}]'))
png_chunk = lambda t, d: struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d) & 0xFFFFFFFF)
texture = (b"\x89PNG\r\n\x1a\n" + png_chunk(b"IHDR", struct.pack(">IIBBBBB", 2, 2, 8, 6, 0, 0, 0))
           + png_chunk(b"IDAT", zlib.compress(b"\x00" + b"\x10\x20\x30\xff" * 2 + b"\x00" + b"\x40\x50\x60\xff" * 2))
           + png_chunk(b"IEND", b""))
uvs = buf[:36] + struct.pack("<6f", 0, 0, 1, 0, 0, 1) + buf[36:]
put("gltf", "textured.gltf", gltf_mesh(uvs, '[{"buffer":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":24},'
                                       '{"buffer":0,"byteOffset":60,"byteLength":6}]',
                                       '[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"},'
                                       '{"bufferView":1,"componentType":5126,"count":3,"type":"VEC2"},'
                                       '{"bufferView":2,"componentType":5123,"count":3,"type":"SCALAR"}]',
                                       '{"attributes":{"POSITION":0,"TEXCOORD_0":1},"indices":2,"material":0}',
                                       extra=',"materials":[{"pbrMetallicRoughness":{"baseColorTexture":{"index":0}}}],'
                                       '"textures":[{"source":0}],"images":[{"uri":"data:image/png;base64,%s"}]'
                                       % base64.b64encode(texture).decode()))
# glTF URIs (gltf_uri_fuzz.cpp): the buffer URI, then after a newline the image URI, in its tree: inside.bin and
# inside.png beside the model, link.bin / link.png pointing out to ../secret.*, fifo.bin, the secrets one folder up
# (and so in the working directory); "@" is the absolute path of that folder, "glb:" makes the model a .glb.
for name, uri in [("inside", "inside.bin"), ("inside_textured", "inside.bin\ninside.png"),
                  ("dotdot", "../secret.bin"), ("dotdot_encoded", "%2e%2e/secret.bin"),
                  ("dotdot_encoded_slash", "%2e%2e%2fsecret.bin"), ("dotdot_backslash", "..\\secret.bin"),
                  ("dotdot_encoded_backslash", "..%5csecret.bin"), ("link", "link.bin"),
                  ("absolute", "@/secret.bin"), ("absolute_inside", "@/model/inside.bin"),
                  ("working_directory", "secret.bin"), ("file_url", "file://@/secret.bin"), ("fifo", "fifo.bin"),
                  ("image_dotdot", "inside.bin\n../secret.png"), ("image_link", "inside.bin\nlink.png"),
                  ("image_working_directory", "inside.bin\nsecret.png"), ("image_absolute", "inside.bin\n@/secret.png"),
                  ("image_fifo", "inside.bin\nfifo.bin"), ("glb_dotdot", "glb:../secret.bin"),
                  ("glb_inside", "glb:inside.bin\ninside.png")]:
    put("gltf_uri", name, uri)


# Frame lists (sequence_fuzz.cpp): byte 0 even for rgbd.match ("DEPTH COLOUR" lines), odd for associations.txt
# ("TIME COLOUR TIME DEPTH"), in its tree: inside_depth.pgm and inside_rgb.ppm in the recording's folder,
# link_depth.pgm pointing out to ../secret_depth.pgm; "@ROOT@" is the tree's absolute path.
for name, kind, text in [
        ("redwood_inside", 0, "inside_depth.pgm inside_rgb.ppm\n"),
        ("tum_inside", 1, "# comment\n0.0 inside_rgb.ppm 0.0 inside_depth.pgm\n0.1 inside_rgb.ppm 0.1 inside_depth.pgm\n"),
        ("redwood_dotdot", 0, "../secret_depth.pgm inside_rgb.ppm\n"),
        ("tum_dotdot_colour", 1, "0 ../secret_rgb.ppm 0 inside_depth.pgm\n"),
        ("redwood_link", 0, "link_depth.pgm inside_rgb.ppm\n"),
        ("redwood_absolute", 0, "@ROOT@/outside/secret_depth.pgm inside_rgb.ppm\n"),
        ("redwood_absolute_inside", 0, "@ROOT@/outside/seq/inside_depth.pgm inside_rgb.ppm\n"),
        ("tum_backslash", 1, "0 inside_rgb.ppm 0 ..\\secret_depth.pgm\n"),
        ("redwood_dot_segments", 0, "./../outside/secret_depth.pgm inside_rgb.ppm\n")]:
    put("sequence", name, bytes([kind]) + text.encode())

# The detector: byte 0 the organized width (0: unorganized), byte 1 the builder and mu, then int16 millimetres.
def cloud(width, mode, points):
    return bytes([width, mode]) + b"".join(struct.pack("<hhh", *p) for p in points)


plane = [(x * 10, y * 10, 1500) for y in range(8) for x in range(16)]
put("detect", "organized_plane", cloud(16, 1, plane))
corner = [(x * 20, 0, 1000 + z * 20) for x in range(10) for z in range(10)] + \
         [(0, y * 20, 1000 + z * 20) for y in range(1, 10) for z in range(10)]
put("detect", "unorganized_corner", cloud(0, 3, corner))
put("detect", "tiny_vccs", cloud(0, 0, plane[:40]))
