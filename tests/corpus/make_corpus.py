#!/usr/bin/env python3
"""Writes the corpus of bad inputs (tests/corpus/<kind>/), each made here byte by byte. Every file must be refused
by `arsurf detect` (clouds and depth images) or `arsurf place` (models) with exit 1 and a message naming it, and
leave no output behind (tests/unit/app/corpus_test.cpp). A file's name says what is wrong with it; the word the
error message must contain follows the last "--" (e.g. "points_lie--POINTS.pcd"). Run it again after changing it;
the files are committed. Inputs that cannot be files in a repository (a missing path, a folder, an unreadable file,
ten million points) are made by the test itself."""
import base64
import os
import shutil
import struct
import zlib

here = os.path.dirname(os.path.abspath(__file__))


def put(kind, name, data):
    d = os.path.join(here, kind)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


for kind in ("pcd", "ply", "depth", "gltf"):
    shutil.rmtree(os.path.join(here, kind), ignore_errors=True)


# ---- PCD ------------------------------------------------------------------------------------------------------
def pcd(fields="x y z", size="4 4 4", typ="F F F", count="1 1 1", w=3, h=1, points=None, data="ascii", extra=""):
    points = w * h if points is None else points
    return (f"# .PCD v0.7\nVERSION 0.7\nFIELDS {fields}\nSIZE {size}\nTYPE {typ}\nCOUNT {count}\nWIDTH {w}\n"
            f"HEIGHT {h}\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS {points}\n{extra}DATA {data}\n")


three = "0 0 1\n0.1 0 1\n0 0.1 1\n"
xyz = lambda pts: b"".join(struct.pack("<fff", *p) for p in pts)
plane = [(0.01 * (i % 20), 0.01 * (i // 20), 1.0) for i in range(400)]
put("pcd", "zero_length--empty.pcd", b"")
put("pcd", "header_cut--DATA.pcd", pcd()[:60])
put("pcd", "binary_body_short--truncated.pcd", pcd(w=400, data="binary").encode() + xyz(plane)[:-100])
put("pcd", "points_lie--POINTS.pcd", pcd(points=5) + three)
put("pcd", "width_height_lie--WIDTH.pcd", pcd(w=2, h=2, points=3) + three)
put("pcd", "ascii_lines_missing--line.pcd", pcd(w=5) + three)
put("pcd", "size_3_float--SIZE.pcd", pcd(size="3 3 3") + three)
put("pcd", "type_q--TYPE.pcd", pcd(typ="Q Q Q") + three)
put("pcd", "x_as_uint8--x.pcd", pcd(size="1 4 4", typ="U F F") + three)
put("pcd", "no_xyz_fields--x.pcd", pcd(fields="a b c") + three)
put("pcd", "binary_in_ascii--line.pcd", pcd().encode() + xyz(plane[:3]))
put("pcd", "infinite_coordinate--finite.pcd", pcd() + "0 0 1\ninf 0 1\n0 0.1 1\n")
put("pcd", "coordinate_1e30--1e8.pcd", pcd() + "0 0 1\n1e30 0 1\n0 0.1 1\n")
put("pcd", "partly_nan_point--NaN.pcd", pcd() + "0 0 1\nnan 0 1\n0 0.1 1\n")
put("pcd", "no_points--no points.pcd", pcd(w=0, points=0))
put("pcd", "all_nan_organized--no valid.pcd", pcd(w=2, h=2) + "nan nan nan\n" * 4)
put("pcd", "one_point--supervoxel.pcd", pcd(w=1) + "0 0 1\n")
put("pcd", "identical_points--supervoxel.pcd", pcd(w=1000) + "0.5 0.5 2\n" * 1000)
soa = b"".join(struct.pack("<3f", *[p[a] for p in plane[:3]]) for a in range(3))
put("pcd", "compressed_sizes_lie--compressed.pcd",
    pcd(data="binary_compressed").encode() + struct.pack("<II", 9999, len(soa)) + soa[:10])
put("pcd", "data_unknown--DATA.pcd", pcd(data="hexadecimal") + three)

# ---- PLY ------------------------------------------------------------------------------------------------------
def ply(n, fmt="ascii", props="property float x\nproperty float y\nproperty float z\n", extra=""):
    return f"ply\nformat {fmt} 1.0\nelement vertex {n}\n{props}{extra}end_header\n"


put("ply", "zero_length--empty.ply", b"")
put("ply", "no_end_header--end_header.ply", ply(3)[:-11])
put("ply", "not_a_ply--ply.ply", "hello\nworld\n")
put("ply", "binary_body_short--truncated.ply", ply(400, "binary_little_endian").encode() + xyz(plane)[:-50])
put("ply", "vertex_count_lies--vertex.ply", ply(10) + three)
put("ply", "format_middle_endian--format.ply", ply(3, "binary_middle_endian") + three)
put("ply", "property_type_quad--property.ply",
    ply(3, props="property quad x\nproperty float y\nproperty float z\n") + three)
put("ply", "no_x_property--x.ply", ply(3, props="property float a\nproperty float b\nproperty float c\n") + three)
put("ply", "binary_in_ascii--line.ply", ply(3).encode() + xyz(plane[:3]))
put("ply", "infinite_coordinate--finite.ply", ply(3) + "0 0 1\n0 inf 1\n0 0.1 1\n")
put("ply", "coordinate_1e30--1e8.ply", ply(3) + "0 0 1\n0 1e30 1\n0 0.1 1\n")
put("ply", "no_vertices--no points.ply", ply(0))
put("ply", "one_point--supervoxel.ply", ply(1) + "0 0 1\n")
put("ply", "identical_points--supervoxel.ply", ply(500) + "1 1 1\n" * 500)
# Found by fuzzing: a list in the vertex element, longer in the second vertex than in the first, made PCL abort.
put("ply", "vertex_list_property--list property.ply",
    ply(2, "binary_little_endian", extra="property list uchar int weights\n").encode()
    + struct.pack("<3fB", 0, 0, 1, 1) + struct.pack("<i", 7) + struct.pack("<3fB", 0, 0.1, 1, 3) + struct.pack("<3i", 1, 2, 3))
# Found by fuzzing: an element of 2 * 10^13 items with no properties takes no bytes, and PCL's parser looped over it.
put("ply", "element_without_properties--no properties.ply",
    ply(3, "binary_little_endian", extra="element v 20000000000000\n").encode() + xyz(plane[:3]))


# ---- depth images ---------------------------------------------------------------------------------------------
def chunk(t, d):
    return struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d) & 0xFFFFFFFF)


def png(w, h, depth_bits, samples):
    fmt = ">H" if depth_bits == 16 else ">B"
    raw = b"".join(b"\x00" + b"".join(struct.pack(fmt, samples[y * w + x]) for x in range(w)) for y in range(h))
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, depth_bits, 0, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


good = png(8, 6, 16, [1000 + i for i in range(48)])
put("depth", "zero_length--image.png", b"")
put("depth", "cut_in_its_data--image.png", good[:len(good) // 2])
put("depth", "text_not_png--image.png", "this is not a picture\n")
put("depth", "eight_bit--16-bit.png", png(8, 6, 8, [100] * 48))
put("depth", "one_row--2 rows.png", png(8, 1, 16, [1000] * 8))
put("depth", "all_zero_depth--no valid.png", png(8, 6, 16, [0] * 48))
put("depth", "pgm_cut--truncated.pgm", b"P5\n8 6\n65535\n" + b"\x03\xe8" * 20)
put("depth", "pgm_ascii_p2--P5.pgm", b"P2\n2 2\n65535\n1 2 3 4\n")
put("depth", "pgm_maxval_255--16-bit.pgm", b"P5\n2 2\n255\n\x01\x02\x03\x04")
put("depth", "tiff_cut--TIFF.tiff", b"II*\x00\x08\x00\x00\x00\x05\x00")

# ---- glTF -----------------------------------------------------------------------------------------------------
tri = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
idx = struct.pack("<3H", 0, 1, 2) + b"\x00\x00"


def gltf(buffers, views, accessors, prim='{"attributes":{"POSITION":0},"indices":1}', extra=""):
    return ('{"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],'
            '"meshes":[{"primitives":[%s]}],"buffers":%s,"bufferViews":%s,"accessors":%s%s}'
            % (prim, buffers, views, accessors, extra))


def data_uri(b):
    return "data:application/octet-stream;base64," + base64.b64encode(b).decode()


buf = tri + idx
buffers = '[{"byteLength":%d,"uri":"%s"}]' % (len(buf), data_uri(buf))
views = '[{"buffer":0,"byteOffset":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":6}]'
acc = ('[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]},'
       '{"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"}]')
put("gltf", "zero_length--glTF.gltf", b"")
put("gltf", "zero_length--glTF.glb", b"")
put("gltf", "broken_json--glTF.gltf", gltf(buffers, views, acc)[:-40])
put("gltf", "wrong_magic--glTF.glb", b"gLTF" + struct.pack("<II", 2, 20) + b"\x00" * 8)
whole = gltf(buffers, views, acc).encode()
whole += b" " * ((4 - len(whole) % 4) % 4)
glb = b"glTF" + struct.pack("<II", 2, 12 + 8 + len(whole)) + struct.pack("<I", len(whole)) + b"JSON" + whole
put("gltf", "glb_cut--glTF.glb", glb[:len(glb) - 30])
put("gltf", "missing_buffer_file--glTF.gltf",
    gltf('[{"byteLength":42,"uri":"no-such-file.bin"}]', views, acc))
put("gltf", "buffer_shorter_than_said--glTF.gltf",
    gltf('[{"byteLength":420,"uri":"%s"}]' % data_uri(buf), views, acc))
put("gltf", "view_past_buffer--buffer view.gltf", gltf(buffers, views.replace('"byteLength":36', '"byteLength":300'), acc))
put("gltf", "accessor_count_too_big--accessor.gltf", gltf(buffers, views, acc.replace('"count":3,"type":"VEC3"', '"count":30,"type":"VEC3"')))
put("gltf", "accessor_does_not_exist--accessor.gltf",
    gltf(buffers, views, acc, prim='{"attributes":{"POSITION":7},"indices":1}'))
bad_idx = tri + struct.pack("<3H", 0, 1, 9) + b"\x00\x00"
put("gltf", "index_past_vertices--index.gltf",
    gltf('[{"byteLength":%d,"uri":"%s"}]' % (len(bad_idx), data_uri(bad_idx)), views, acc))
put("gltf", "positions_not_vec3--POSITION.gltf", gltf(buffers, views, acc.replace('"type":"VEC3"', '"type":"VEC2"')))
put("gltf", "no_position--POSITION.gltf", gltf(buffers, views, acc, prim='{"attributes":{},"indices":1}'))
put("gltf", "node_names_no_mesh--mesh.gltf", gltf(buffers, views, acc).replace('"nodes":[{"mesh":0}]', '"nodes":[{"mesh":5}]'))
put("gltf", "material_does_not_exist--material.gltf",
    gltf(buffers, views, acc, prim='{"attributes":{"POSITION":0},"indices":1,"material":3}'))

for kind in ("pcd", "ply", "depth", "gltf"):
    print(kind, len(os.listdir(os.path.join(here, kind))))
