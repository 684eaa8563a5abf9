#!/usr/bin/env python3
"""Writes the corpus of bad inputs (tests/corpus/<kind>/), each made here byte by byte. Every file must be refused
by `arsurf detect` (clouds and depth images) or `arsurf place` (models) with exit 1 and a message naming it, and
leave no output behind (tests/cli/hostile_test.cpp). A file's name says what is wrong with it; the word the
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
shutil.rmtree(os.path.join(here, "accepted", "gltf"), ignore_errors=True)
for kind in ("pcd", "ply", "depth"):
    shutil.rmtree(os.path.join(here, "accepted", kind), ignore_errors=True)


# ---- PCD ------------------------------------------------------------------------------------------------------
def pcd(fields="x y z", size="4 4 4", typ="F F F", count="1 1 1", w=3, h=1, points=None, data="ascii", extra=""):
    points = w * h if points is None else points
    return (f"# .PCD v0.7\nVERSION 0.7\nFIELDS {fields}\nSIZE {size}\nTYPE {typ}\nCOUNT {count}\nWIDTH {w}\n"
            f"HEIGHT {h}\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS {points}\n{extra}DATA {data}\n")


three = "0 0 1\n0.1 0 1\n0 0.1 1\n"
xyz = lambda pts: b"".join(struct.pack("<fff", *p) for p in pts)
plane = [(0.01 * (i % 20), 0.01 * (i // 20), 1.0) for i in range(400)]
put("pcd", "zero_length--empty.pcd", b"")
put("pcd", "header_cut--header keyword.pcd", pcd()[:60])
put("pcd", "binary_body_short--holds only.pcd", pcd(w=400, data="binary").encode() + xyz(plane)[:-100])
put("pcd", "points_lie--POINTS.pcd", pcd(points=5) + three)
put("pcd", "width_height_lie--WIDTH.pcd", pcd(w=2, h=2, points=3) + three)
put("pcd", "ascii_lines_missing--bytes of ascii data.pcd", pcd(w=5) + three)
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


def many_fields(n, count, last=None):
    """x y z and n float fields of COUNT `count` (the last of COUNT `last`): FIELDS, SIZE, TYPE and COUNT."""
    counts = [str(count)] * n
    if last is not None:
        counts[-1] = str(last)
    return dict(fields="x y z " + " ".join("f%d" % i for i in range(n)), size=" ".join(["4"] * (n + 3)),
                typ=" ".join(["F"] * (n + 3)), count="1 1 1 " + " ".join(counts))


# Sizes a header gives that the file's bytes cannot back up: PCL allocates them before it reads the body.
lzf_4g = 357913941  # 12 bytes a point: 4294967292 bytes, the most a 32-bit size says, from a 39-byte block
put("pcd", "lzf_block_claims_4_gb--cannot hold.pcd", pcd(w=lzf_4g, data="binary_compressed").encode()
    + struct.pack("<II", 39, lzf_4g * 12) + b"\x1f" + b"\0" * 32 + b"\xe0\xff\x00" * 2)
put("pcd", "lzf_block_past_88_fold--88-fold.pcd", pcd(w=300, data="binary_compressed").encode()
    + struct.pack("<II", 40, 3600) + b"\x1f" + b"\0" * 32 + b"\xe0\xff\x00" * 2 + b"\0")
put("pcd", "thousand_counts_of_2e20--hold at most.pcd", pcd(w=1, **many_fields(997, 1 << 20)) + "0 0 1\n")
put("pcd", "size_wraps_64_bits--2^64.pcd", pcd(w=1 << 31, data="binary", **many_fields(2048, 1 << 20, (1 << 20) - 3))
    + "x")
put("pcd", "ascii_values_past_the_body--hold at most.pcd", pcd(w=100, h=2) + three)
put("pcd", "count_past_2e20--COUNT.pcd", pcd(fields="x y z i", size="4 4 4 4", typ="F F F F", count="1 1 1 1048577",
                                             w=1) + "0 0 1 0\n")
# The refused relatives of headers PCL reads (PCL 1.13's pcd_io.cpp fails on these too, or reads other data).
put("pcd", "height_without_width--WIDTH.pcd", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nHEIGHT 1\nPOINTS 3\nDATA ascii\n"
    + three)
put("pcd", "size_without_type--TYPE.pcd", "FIELDS x y z\nSIZE 8 8 8\nPOINTS 3\nDATA ascii\n" + three)
put("pcd", "negative_nan_in_one_coordinate--NaN.pcd", pcd() + "0 0 1\n-nan 0 1\n0 0.1 1\n")
# Text of the file in messages: cut and masked.
put("pcd", "escape_sequence_keyword--keyword.pcd",
    "\x1b[2J\x1b[31mVERSION 0.7\n" + pcd()[len("# .PCD v0.7\n"):] + three)
put("pcd", "value_of_10000_letters--characters.pcd", pcd() + "0 0 1\n0 0 " + "a" * 10000 + "\n0 0.1 1\n")


def put_accepted(kind, name, data):
    """A legitimate file of tests/corpus/accepted/<kind>/, which `arsurf detect` must read (exit 0)."""
    put(os.path.join("accepted", kind), name, data)


# Files PCL reads that arsurf refused: the points are `plane`, 20 x 20 at 1 cm, which the detector takes.
lines = "".join("%g %g %g\n" % p for p in plane)
spelled = lines.splitlines(True)
for i, nan in [(21, "-nan -nan -nan\n"), (42, "nan NaN +nan\n"), (63, "-NaN nan(0x1) NAN\n")]:
    spelled[i] = nan  # C's printf writes a negative NaN as "-nan": a missing point, as PCL reads it
put_accepted("pcd", "nan_spellings_organized.pcd", pcd(w=20, h=20) + "".join(spelled))
put_accepted("pcd", "v05_without_width_and_height.pcd",
             "# .PCD v.5 - Point Cloud Data file format\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nPOINTS 400\n"
             "DATA ascii\n" + lines)
put_accepted("pcd", "v05_without_version_size_and_type.pcd", b"FIELDS x y z\nPOINTS 400\nDATA binary\n" + xyz(plane))
put_accepted("pcd", "comment_over_1_mib.pcd", "# " + "scanner metadata " * 61681 + "\n" + pcd(w=400) + lines)
print("accepted/pcd", len(os.listdir(os.path.join(here, "accepted", "pcd"))))

# ---- PLY ------------------------------------------------------------------------------------------------------
def ply(n, fmt="ascii", props="property float x\nproperty float y\nproperty float z\n", extra=""):
    return f"ply\nformat {fmt} 1.0\nelement vertex {n}\n{props}{extra}end_header\n"


put("ply", "zero_length--empty.ply", b"")
put("ply", "no_end_header--end_header.ply", ply(3)[:-11])
put("ply", "not_a_ply--ply.ply", "hello\nworld\n")
put("ply", "binary_body_short--holds only.ply", ply(400, "binary_little_endian").encode() + xyz(plane)[:-50])
put("ply", "vertex_count_lies--vertex.ply", ply(10) + three)
put("ply", "format_middle_endian--format.ply", ply(3, "binary_middle_endian") + three)
put("ply", "property_type_quad--property.ply",
    ply(3, props="property quad x\nproperty float y\nproperty float z\n") + three)
put("ply", "no_x_property--x.ply", ply(3, props="property float a\nproperty float b\nproperty float c\n") + three)
put("ply", "binary_in_ascii--values but the header lists.ply", ply(3).encode() + xyz(plane[:3]))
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
# Counts the body cannot back up, in every element (a range grid after the vertices too: PCL sizes its data by
# obj_info and reserves 24 bytes a cell), and sizes past 64 bits or PCL's ints.
grid = "element range_grid 4000000000\nproperty list uchar int vertex_indices\n"
sides = "obj_info num_cols 2000000000\nobj_info num_rows 2\n"
put("ply", "range_grid_claims_4e9_cells--range_grid.ply",
    ("ply\nformat binary_little_endian 1.0\n" + sides + ply(3, extra=grid)[len("ply\nformat ascii 1.0\n"):]).encode()
    + xyz(plane[:3]) + b"\x01\x00\x00\x00\x00")
put("ply", "ascii_range_grid_claims_4e9_cells--values.ply",
    "ply\nformat ascii 1.0\n" + sides + ply(3, extra=grid)[len("ply\nformat ascii 1.0\n"):] + three + "1 0\n")
put("ply", "range_grid_without_obj_info--obj_info.ply",
    ply(3, extra="element range_grid 4\nproperty list uchar int vertex_indices\n") + three + "1 0\n1 1\n1 2\n0\n")
put("ply", "element_count_wraps_64_bits--2^64.ply",
    ply(3, "binary_little_endian", extra="element big 9223372036854775808\nproperty int v\n").encode() + xyz(plane[:3]))
put("ply", "obj_info_sides_disagree--num_cols.ply",
    "ply\nformat ascii 1.0\nobj_info num_cols 2\nobj_info num_rows 2\n" + ply(3)[len("ply\nformat ascii 1.0\n"):]
    + three)
put("ply", "obj_info_past_an_int--num_cols.ply",
    "ply\nformat ascii 1.0\nobj_info num_cols 2147483648\n" + ply(3)[len("ply\nformat ascii 1.0\n"):] + three)
# Found by fuzzing: a range-grid cell naming vertex -1 (PCL multiplies it by the point's size in 32 bits, the bound
# check wraps, and it read 4 GiB before its data); binary after a face list, and ascii past the last vertex.
grid2x2 = "obj_info num_cols 2\nobj_info num_rows 2\n"
face_and_grid = ("element face 1\nproperty list uchar int vertex_indices\n"
                 "element range_grid 4\nproperty list uchar int vertex_indices\n")
put("ply", "range_grid_cell_names_vertex_minus_one--names vertex -1.ply",
    ("ply\nformat binary_little_endian 1.0\n" + grid2x2 + ply(3, extra=face_and_grid)[len("ply\nformat ascii 1.0\n"):])
    .encode() + xyz(plane[:3]) + struct.pack("<B3i", 3, 0, 1, 2)
    + struct.pack("<Bi", 1, 0) + struct.pack("<Bi", 1, -1) + b"\x00" + struct.pack("<Bi", 1, 2))
put("ply", "ascii_range_grid_cell_past_the_vertices--names vertex 3.ply",
    "ply\nformat ascii 1.0\n" + grid2x2 + ply(3, extra=face_and_grid)[len("ply\nformat ascii 1.0\n"):] + three
    + "3 0 1 2\n1 0\n1 3\n0\n1 2\n")
put("ply", "second_vertex_element--second element.ply",
    ply(3, extra="element vertex 3\nproperty float x\nproperty float y\nproperty float z\n") + three + three)
# Found by fuzzing: PCL asserts (aborts) on an obj_info line indented by a blank.
put("ply", "obj_info_indented--obj_info.ply",
    "ply\nformat ascii 1.0\n\tobj_info scanner\n" + ply(3)[len("ply\nformat ascii 1.0\n"):] + three)
# Text of the file in messages: cut and masked.
put("ply", "escape_sequence_keyword--keyword.ply", "ply\nformat ascii 1.0\n\x1b]0;owned\x07 x\n" + three)
put("ply", "coordinate_of_10000_letters--characters.ply", ply(3) + "0 0 1\n0 0 " + "a" * 10000 + "\n0 0.1 1\n")
# Files PCL reads that arsurf refused: comment and obj_info lines over 1 MiB (PCL's parser reads any line), and
# NaN as C writes it (missing vertices, dropped).
long_header = ("comment " + "scanner metadata " * 61681 + "\nobj_info " + "scanner metadata " * 61681 + "\n")
put_accepted("ply", "comment_and_obj_info_over_1_mib.ply",
             "ply\nformat ascii 1.0\n" + long_header + ply(400)[len("ply\nformat ascii 1.0\n"):] + lines)
put_accepted("ply", "nan_vertices.ply", ply(403) + lines + "-nan -nan -nan\nnan NaN +nan\n-NaN -nan nan\n")
# An organized cloud as PCL's writer stores one (pcl_pcd2ply): the valid points, then a range grid of 21 x 20 cells,
# each naming its point or none (the last column is missing data).
organized = b"".join(struct.pack("<Bi", 1, (c // 21) * 20 + c % 21) if c % 21 < 20 else b"\x00" for c in range(420))
put_accepted("ply", "organized_range_grid.ply",
             ("ply\nformat binary_little_endian 1.0\nobj_info num_cols 21\nobj_info num_rows 20\n"
              + ply(400, extra="element face 0\nproperty list uchar int vertex_indices\nelement range_grid 420\n"
                    "property list uchar int vertex_indices\n")[len("ply\nformat ascii 1.0\n"):]).encode()
             + xyz(plane) + organized)
print("accepted/ply", len(os.listdir(os.path.join(here, "accepted", "ply"))))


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


def png_header(w, h, depth_bits, colour_type):
    """A PNG whose header says w x h, with no image after it (an IDAT of nothing): what a reader learns before
    decoding is all there is."""
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, depth_bits, colour_type, 0, 0, 0))
            + chunk(b"IDAT", b"\x78\x9c\x03\x00") + chunk(b"IEND", b""))


def tiff_header(w, h):
    """A little-endian TIFF directory of a w x h 16-bit grey image in one strip of 2 bytes: its tags are all there
    is (the strip is far shorter than they say)."""
    tags = [(256, 4, w), (257, 4, h), (258, 3, 16), (259, 3, 1), (262, 3, 1), (273, 4, 8), (277, 3, 1),
            (278, 4, h), (279, 4, 2)]
    ifd = struct.pack("<H", len(tags)) + b"".join(struct.pack("<HHII", t, k, 1, v) for t, k, v in tags)
    return b"II*\x00" + struct.pack("<I", 10) + b"\x00\x00" + ifd + b"\x00\x00\x00\x00"


# Image sizes from the header, before decoding: more than 2^23 pixels (3840 x 2160 fits) is refused. A mostly-blank
# 16384 x 16384 PNG is a few hundred kB and took 3.7 GB to decode.
put("depth", "png_header_16384_squared--pixels.png", png_header(16384, 16384, 16, 0))
put("depth", "pgm_header_5000_squared--pixels.pgm", b"P5\n5000 5000\n65535\n")
put("depth", "pgm_sides_wrap_64_bits--2^64.pgm", b"P5\n4294967296 4294967296\n65535\n")
put("depth", "tiff_header_4096x2049--pixels.tiff", tiff_header(4096, 2049))


def frame_folder(name, depth_png, rgb=None, intrinsics=None):
    """A case in PCL's grabber layout, tests/corpus/depth/NAME--word/: input_depth.png (the input), with
    input_rgb.png and input_intrinsics.xml beside it, which the reader finds by their names."""
    folder = os.path.join("depth", name)
    put(folder, "input_depth.png", depth_png)
    if rgb is not None:
        put(folder, "input_rgb.png", rgb)
    if intrinsics is not None:
        put(folder, "input_intrinsics.xml", intrinsics)


def grabber_xml(fx="525", fy="525", cx="3.5", cy="2.5", scale="0.001"):
    return ("<?xml version=\"1.0\"?>\n<depth>\n<focal_length_x>%s</focal_length_x>\n<focal_length_y>%s"
            "</focal_length_y>\n<principal_point_x>%s</principal_point_x>\n<principal_point_y>%s"
            "</principal_point_y>\n<z_multiplication_factor>%s</z_multiplication_factor>\n</depth>\n"
            % (fx, fy, cx, cy, scale))


# The colour image's size is checked against the depth's from its header, before it is decoded; the RGB-D
# values, from the command line or an intrinsics file, must lie in their ranges (1e-30 and 1e30 made points 1e30 m
# away, and PCL's octree asserted).
frame_folder("colour_header_2000_squared--colour", good, rgb=png_header(2000, 2000, 8, 2))
frame_folder("colour_header_16384_squared--pixels", good, rgb=png_header(16384, 16384, 8, 2))
frame_folder("colour_not_an_image--image", good, rgb=b"this is not a picture\n")
frame_folder("intrinsics_focal_1e-30--focal length", good, intrinsics=grabber_xml(fx="1e-30", fy="1e-30"))
frame_folder("intrinsics_depth_scale_1e30--depth scale", good, intrinsics=grabber_xml(scale="1e30"))
frame_folder("intrinsics_principal_point_1e6--principal point", good, intrinsics=grabber_xml(cx="1e6"))
frame_folder("intrinsics_focal_not_a_number--not a number", good, intrinsics=grabber_xml(fx="five hundred"))
# The companions the depth file's name implies are read from beside it, never through a link out of its folder.
frame_folder("colour_symlink_out--symbolic link", good)
os.symlink("../../pcd/one_point--supervoxel.pcd", os.path.join(here, "depth", "colour_symlink_out--symbolic link",
                                                                "input_rgb.png"))
frame_folder("intrinsics_symlink_out--symbolic link", good)
os.symlink("/etc/hostname", os.path.join(here, "depth", "intrinsics_symlink_out--symbolic link",
                                         "input_intrinsics.xml"))
# Depth frames that must be read: a tilted plane of 64 x 48 pixels, 1.0 to 1.3 m.
tilted = [1000 + 5 * x + 2 * y for y in range(48) for x in range(64)]
put_accepted("depth", "tilted_plane.png", png(64, 48, 16, tilted))
put_accepted("depth", "tilted_plane.pgm", b"P5\n64 48\n65535\n" + b"".join(struct.pack(">H", d) for d in tilted))
print("accepted/depth", len(os.listdir(os.path.join(here, "accepted", "depth"))))

# ---- glTF -----------------------------------------------------------------------------------------------------
# Files, and folders NAME--word/ whose model is input.gltf (or .glb) with the files it names beside it; then
# legitimate models in accepted/gltf/ that must be read. FIFOs cannot be committed: the unit tests make them.
tri = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
idx = struct.pack("<3H", 0, 1, 2) + b"\x00\x00"


def gltf(buffers, views, accessors, prim='{"attributes":{"POSITION":0},"indices":1}', extra="",
         nodes='[{"mesh":0}]', roots="[0]"):
    return ('{"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":%s}],"nodes":%s,'
            '"meshes":[{"primitives":[%s]}],"buffers":%s,"bufferViews":%s,"accessors":%s%s}'
            % (roots, nodes, prim, buffers, views, accessors, extra))


def data_uri(b, mime="application/octet-stream"):
    return "data:%s;base64,%s" % (mime, base64.b64encode(b).decode())


def glb_of(json_text, bin_chunk=b""):
    whole = json_text.encode()
    whole += b" " * ((4 - len(whole) % 4) % 4)
    body = struct.pack("<I", len(whole)) + b"JSON" + whole
    if bin_chunk:
        bin_chunk += b"\x00" * ((4 - len(bin_chunk) % 4) % 4)
        body += struct.pack("<I", len(bin_chunk)) + b"BIN\x00" + bin_chunk
    return b"glTF" + struct.pack("<II", 2, 12 + len(body)) + body


def case_folder(name, model, files=(), links=()):
    """A folder case: the model as input.gltf (or .glb), `files` (name, bytes) and `links` (name, target) beside it."""
    d = os.path.join(here, "gltf", name)
    os.makedirs(d)
    ext = ".glb" if isinstance(model, bytes) and model[:4] == b"glTF" else ".gltf"
    put(os.path.join("gltf", name), "input" + ext, model)
    for f, data in files:
        put(os.path.join("gltf", name, os.path.dirname(f)), os.path.basename(f), data)
    for f, target in links:
        os.symlink(target, os.path.join(d, f))


def png_header_only(w, h):
    """A PNG whose header says w x h RGBA, with no picture after it: only a reader that checks the size from the
    header before decoding refuses it for its size."""
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 6, 0, 0, 0))
            + chunk(b"IDAT", b"\x78\x9c\x03\x00") + chunk(b"IEND", b""))


buf = tri + idx
buffers = '[{"byteLength":%d,"uri":"%s"}]' % (len(buf), data_uri(buf))
views = '[{"buffer":0,"byteOffset":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":6}]'
acc = ('[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]},'
       '{"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"}]')
external = lambda uri: '[{"byteLength":%d,"uri":"%s"}]' % (len(buf), uri)
textured = lambda image: (',"materials":[{"pbrMetallicRoughness":{"baseColorTexture":{"index":0}}}],'
                          '"textures":[{"source":0}],"images":[%s]' % image)
textured_prim = '{"attributes":{"POSITION":0},"indices":1,"material":0}'
put("gltf", "zero_length--glTF.gltf", b"")
put("gltf", "zero_length--glTF.glb", b"")
put("gltf", "broken_json--glTF.gltf", gltf(buffers, views, acc)[:-40])
put("gltf", "wrong_magic--glTF.glb", b"gLTF" + struct.pack("<II", 2, 20) + b"\x00" * 8)
glb = glb_of(gltf(buffers, views, acc))
put("gltf", "glb_cut--glTF.glb", glb[:len(glb) - 30])
put("gltf", "missing_buffer_file--no such file.gltf", gltf(external("no-such-file.bin"), views, acc))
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

# Files outside the model's folder: each URI form, for buffers and images. The word is what the refusal says.
for name, uri in [("buffer_dotdot--climbs out", "../../make_corpus.py"),
                  ("buffer_url_encoded_dotdot--climbs out", "%2e%2e%2f%2e%2e%2fmake_corpus.py"),
                  ("buffer_backslash_dotdot--climbs out", "..\\\\..\\\\make_corpus.py"),
                  ("buffer_inner_dotdot--climbs out", "sub/../../../make_corpus.py"),
                  ("buffer_absolute--absolute path", "/etc/passwd"),
                  ("buffer_url_encoded_absolute--absolute path", "%2fetc%2fhostname"),
                  ("buffer_file_url--URL", "file:///etc/passwd"),
                  ("buffer_empty_uri--empty file name", ""),
                  # Found in the working directory of a CMake build (ctest runs there), never beside the model:
                  # tinygltf looked in "." when the file was not beside the model.
                  ("buffer_only_in_working_directory--no such file", "CTestTestfile.cmake")]:
    put("gltf", name + ".gltf", gltf(external(uri), views, acc))
for name, uri in [("image_dotdot--climbs out", "../../make_corpus.py"),
                  ("image_absolute--absolute path", "/etc/hostname"),
                  ("image_url--URL", "https://example.com/texture.png"),
                  ("image_missing--no such file", "texture.png")]:
    put("gltf", name + ".gltf", gltf(buffers, views, acc, prim=textured_prim, extra=textured('{"uri":"%s"}' % uri)))
case_folder("buffer_symlink_out--symbolic link", gltf(external("buffer.bin"), views, acc),
            links=[("buffer.bin", "../../make_corpus.py")])
case_folder("buffer_symlink_absolute--symbolic link", gltf(external("buffer.bin"), views, acc),
            links=[("buffer.bin", "/etc/passwd")])
case_folder("image_symlink_out--symbolic link",
            gltf(buffers, views, acc, prim=textured_prim, extra=textured('{"uri":"texture.png"}')),
            links=[("texture.png", "/etc/passwd")])
case_folder("buffer_is_a_folder--directory", gltf(external("sub"), views, acc), files=[("sub/README", "a folder\n")])
case_folder("glb_buffer_symlink_out--symbolic link", glb_of(gltf(external("buffer.bin"), views, acc)),
            links=[("buffer.bin", "../../make_corpus.py")])

# JSON nested past kMaxJsonDepth (64): 30,000 levels overflowed the stack while tinygltf copied them.
deep = lambda levels: "[" * levels + "]" * levels
put("gltf", "json_30000_deep--levels deep.gltf", gltf(buffers, views, acc, extra=',"extras":' + deep(30000)))
put("gltf", "glb_json_30000_deep--levels deep.glb", glb_of(gltf(buffers, views, acc, extra=',"extras":' + deep(30000))))
put("gltf", "json_65_deep_in_extensions--levels deep.gltf",
    gltf(buffers, views, acc, extra=',"extensions":' + '{"a":' * 64 + "0" + "}" * 64))
# (count - 1) * 12 + 12 + byteOffset wraps past 2^64 to 4, inside the 36-byte view: once 1.5e18 elements read.
put("gltf", "accessor_count_wraps--runs past the end.gltf",
    gltf(buffers, views, acc.replace('"count":3,"type":"VEC3"', '"byteOffset":8,"count":1537228672809129301,"type":"VEC3"')))

# Node graphs that are not trees: 41 levels of two nodes each the parent of both below (2^40 paths), and the rest.
dag = ",".join('{"children":[%d,%d]}' % (2 * lv + 2, 2 * lv + 3) for lv in range(40) for _ in range(2))
put("gltf", "node_dag_2e40_paths--child of both.gltf",
    gltf(buffers, views, acc, nodes="[" + dag + ',{"mesh":0},{"mesh":0}]', roots="[0,1]"))
put("gltf", "node_listed_twice--listed twice.gltf",
    gltf(buffers, views, acc, nodes='[{"children":[1,1]},{"mesh":0}]'))
put("gltf", "node_cycle--cycle.gltf", gltf(buffers, views, acc, nodes='[{"children":[1],"mesh":0},{"children":[0]}]'))
put("gltf", "node_own_child--cycle.gltf", gltf(buffers, views, acc, nodes='[{"children":[0],"mesh":0}]'))
put("gltf", "scene_lists_node_twice--twice.gltf", gltf(buffers, views, acc, roots="[0,0]"))
chain = ",".join('{"children":[%d]}' % (k + 1) for k in range(300))
put("gltf", "node_chain_300_deep--levels deep.gltf", gltf(buffers, views, acc, nodes="[" + chain + ',{"mesh":0}]'))

# Memory out of proportion: textures over kMaxTexturePixels (4096 x 4096) by their headers, values from no bytes.
put("gltf", "texture_16384_squared--4096x4096.gltf",
    gltf(buffers, views, acc, prim=textured_prim,
         extra=textured('{"uri":"%s"}' % data_uri(png_header_only(16384, 16384), "image/png"))))
wide = png_header_only(65536, 257)  # 16,842,752 pixels: just over, in another shape
put("gltf", "texture_in_glb_view_65536_wide--4096x4096.glb",
    glb_of(gltf('[{"byteLength":%d}]' % (len(buf) + len(wide)),
                views[:-1] + ',{"buffer":0,"byteOffset":%d,"byteLength":%d}]' % (len(buf), len(wide)), acc,
                prim=textured_prim, extra=textured('{"bufferView":2,"mimeType":"image/png"}')), buf + wide))
put("gltf", "texture_gif--neither PNG nor JPEG.gltf",
    gltf(buffers, views, acc, prim=textured_prim, extra=textured('{"uri":"%s"}' % data_uri(b"GIF89a\x01\x00\x01\x00", "image/gif"))))
sparse = '"sparse":{"count":1,"indices":{"bufferView":1,"componentType":5123},"values":{"bufferView":0}}'
put("gltf", "sparse_without_view_2e26--sparse accessor.gltf",
    gltf(buffers, views, acc.replace('{"bufferView":0,"componentType":5126,"count":3,',
                                     '{"componentType":5126,%s,"count":67108864,' % sparse)))
put("gltf", "accessor_without_view_2e26--without a buffer view.gltf",
    gltf(buffers, views, acc.replace('{"bufferView":0,"componentType":5126,"count":3,', '{"componentType":5126,"count":67108864,')))
# 2^24 + 2 zero vertices (no buffer view, no indices) drawn by two nodes: 4 past kMaxPoints (2^25).
put("gltf", "instances_past_the_vertex_limit--vertices.gltf",
    gltf(buffers, views, '[{"componentType":5126,"count":16777218,"type":"VEC3"}]', prim='{"attributes":{"POSITION":0}}',
         nodes='[{"children":[1,2]},{"mesh":0},{"mesh":0}]'))
put("gltf", "sparse_index_past_count--sparse index.gltf",
    gltf('[{"byteLength":%d,"uri":"%s"}]' % (len(bad_idx), data_uri(bad_idx)), views,
         acc.replace('"count":3,"type":"VEC3"', '"count":3,"type":"VEC3",' + sparse.replace('"count":1', '"count":3'))))
put("gltf", "sparse_values_past_view--sparse values.gltf",
    gltf(buffers, views, acc.replace('"count":3,"type":"VEC3"', '"count":3,"type":"VEC3",' + sparse.replace(
        '"values":{"bufferView":0}', '"values":{"bufferView":0,"byteOffset":30}'))))

# Extensions a model requires but arsurf does not implement.
for ext in ("KHR_draco_mesh_compression", "EXT_meshopt_compression", "KHR_texture_basisu"):
    put("gltf", "requires_%s--%s.gltf" % (ext.lower(), ext),
        gltf(buffers, views, acc, extra=',"extensionsUsed":["%s"],"extensionsRequired":["%s"]' % (ext, ext)))


# Legitimate models that were refused once, or must go on being read: each must load.
def mesh_gltf(data, views_json, accessors, prim, node='{"mesh":0}', extra=""):
    return ('{"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[%s],"meshes":[{"primitives":[%s]}],'
            '"buffers":[{"byteLength":%d,"uri":"%s"}],"bufferViews":%s,"accessors":%s%s}'
            % (node, prim, len(data), data_uri(data), views_json, accessors, extra))


# A quad as two triangles; vertices 1 and 3 moved by a sparse accessor (indices 1, 3; values (5,0,0), (0,7,0)).
quad = (struct.pack("<12f", 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0) + struct.pack("<8H", 0, 1, 2, 0, 2, 3, 1, 3)
        + struct.pack("<6f", 5, 0, 0, 0, 7, 0))
quad_views = ('[{"buffer":0,"byteLength":48},{"buffer":0,"byteOffset":48,"byteLength":12},'
              '{"buffer":0,"byteOffset":60,"byteLength":4},{"buffer":0,"byteOffset":64,"byteLength":24}]')
quad_sparse = ('"min":[0,0,0],"max":[5,7,0],'  # of the vertices after the replacement
               '"sparse":{"count":2,"indices":{"bufferView":2,"componentType":5123},"values":{"bufferView":3}}')
quad_indices = '{"bufferView":1,"componentType":5123,"count":6,"type":"SCALAR"}'
for name, view in [("sparse_positions.gltf", '"bufferView":0,'), ("sparse_from_zeros.gltf", "")]:
    put_accepted("gltf", name, mesh_gltf(quad, quad_views, '[{%s"componentType":5126,"count":4,"type":"VEC3",%s},%s]'
                                         % (view, quad_sparse, quad_indices), '{"attributes":{"POSITION":0},"indices":1}'))
# KHR_mesh_quantization: a triangle's positions as integers (the node's scale dequantizes), normals as normalized
# byte, texture coordinates as normalized unsigned short; vertex attributes 4-byte aligned.
q_rest = struct.pack("<12b", 0, 0, 127, 0, 0, 0, 127, 0, 0, 0, 127, 0) + struct.pack("<6H", 0, 0, 65535, 0, 0, 65535)
q_required = ',"extensionsUsed":["KHR_mesh_quantization"],"extensionsRequired":["KHR_mesh_quantization"]'
for name, fmt, one, stride, position, scale in [
        ("quantized_short_positions.gltf", "<12h", 1000, 8, '"componentType":5122', 0.001),
        ("quantized_unsigned_short_positions.gltf", "<12H", 1000, 8, '"componentType":5123', 0.001),
        ("quantized_normalized_byte_positions.gltf", "<12b", 127, 4, '"componentType":5120,"normalized":true', 1),
        ("quantized_unsigned_byte_positions.gltf", "<12B", 100, 4, '"componentType":5121', 0.01)]:
    positions = struct.pack(fmt, 0, 0, 0, 0, one, 0, 0, 0, 0, one, 0, 0)
    n = len(positions)
    q_views = ('[{"buffer":0,"byteLength":%d,"byteStride":%d},{"buffer":0,"byteOffset":%d,"byteLength":12,"byteStride":4},'
               '{"buffer":0,"byteOffset":%d,"byteLength":12}]' % (n, stride, n, n + 12))
    put_accepted("gltf", name, mesh_gltf(positions + q_rest, q_views,
                                         '[{"bufferView":0,%s,"count":3,"type":"VEC3","min":[0,0,0],"max":[%d,%d,0]},'
                                         '{"bufferView":1,"componentType":5120,"normalized":true,"count":3,"type":"VEC3"},'
                                         '{"bufferView":2,"componentType":5123,"normalized":true,"count":3,"type":"VEC2"}]'
                                         % (position, one, one),
                                         '{"attributes":{"POSITION":0,"NORMAL":1,"TEXCOORD_0":2}}',
                                         node='{"mesh":0,"scale":[%g,%g,%g]}' % (scale, scale, scale), extra=q_required))
# glTF-Sample-Assets' MeshPrimitiveModes hexagon: the strip [2,3,1,4,6,5] and the fan [0,1,2,3,4,5,6,1].
c = struct.unpack("<f", struct.pack("<f", 3 ** 0.5 / 2))[0]  # as the float the file holds, for min and max
hexagon = (struct.pack("<21f", 0, 0, 0, c, -0.5, 0, c, 0.5, 0, 0, 1, 0, -c, 0.5, 0, -c, -0.5, 0, 0, -1, 0)
           + struct.pack("<6H", 2, 3, 1, 4, 6, 5) + struct.pack("<8H", 0, 1, 2, 3, 4, 5, 6, 1))
hex_views = '[{"buffer":0,"byteLength":84},{"buffer":0,"byteOffset":84,"byteLength":12},{"buffer":0,"byteOffset":96,"byteLength":16}]'
hex_positions = '{"bufferView":0,"componentType":5126,"count":7,"type":"VEC3","min":[%r,-1,0],"max":[%r,1,0]}' % (-c, c)
for name, view, count, mode in [("triangle_strip.gltf", 1, 6, 5), ("triangle_fan.gltf", 2, 8, 6)]:
    put_accepted("gltf", name, mesh_gltf(hexagon, hex_views, '[%s,{"bufferView":%d,"componentType":5123,"count":%d,'
                                         '"type":"SCALAR"}]' % (hex_positions, view, count),
                                         '{"attributes":{"POSITION":0},"indices":1,"mode":%d}' % mode))
put_accepted("gltf", "triangle_strip_without_indices.glb",  # the vertices in the BIN chunk
             glb_of(mesh_gltf(b"", '[{"buffer":0,"byteLength":84}]', "[%s]" % hex_positions,
                              '{"attributes":{"POSITION":0},"mode":5}').replace(
                                  '{"byteLength":0,"uri":"%s"}' % data_uri(b""), '{"byteLength":84}'), hexagon[:84]))
put_accepted("gltf", "extensions_only_used.gltf",
             gltf(buffers, views, acc, extra=',"extensionsUsed":["EXT_arsurf_unknown","KHR_texture_transform"]'))
# A scene root that is also some node's child: glTF forbids it, but UniGLTF writes it (Kenney's models); three.js
# draws the node once, as a root.
put_accepted("gltf", "scene_root_is_also_a_child.gltf",
             gltf(buffers, views, acc, nodes='[{"children":[1]},{"mesh":0}]', roots="[1]"))
# A model whose buffer and texture lie beside it, one reached through a link that stays in the folder.
beside = os.path.join("accepted", "gltf", "beside_the_model")
uvs = struct.pack("<6f", 0, 0, 1, 0, 0, 1)
os.makedirs(os.path.join(here, beside))
put(beside, "input.gltf",
    gltf(external("sub%2Fbuffer.bin").replace('"byteLength":%d' % len(buf), '"byteLength":%d' % (len(buf) + len(uvs))),
         views[:-1] + ',{"buffer":0,"byteOffset":%d,"byteLength":24}]' % len(buf),
         acc[:-1] + ',{"bufferView":2,"componentType":5126,"count":3,"type":"VEC2"}]',
         prim='{"attributes":{"POSITION":0,"TEXCOORD_0":2},"indices":1,"material":0}',
         extra=textured('{"uri":"texture-link.png"}')))
put(os.path.join(beside, "sub"), "buffer.bin", buf + uvs)
put(beside, "texture.png", png(2, 2, 8, [10, 20, 30, 40]))
os.symlink("texture.png", os.path.join(here, beside, "texture-link.png"))
print("accepted/gltf", len(os.listdir(os.path.join(here, "accepted", "gltf"))))

for kind in ("pcd", "ply", "depth", "gltf"):
    print(kind, len(os.listdir(os.path.join(here, kind))))
