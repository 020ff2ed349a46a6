#!/usr/bin/env python3
"""Writes the small input files of the command-line tests (cli_test.cmake):
meshes the tool must answer, in every format, and hostile files it must
refuse. Run from this directory; the files are committed, so the tests do
not need Python."""
import math
import struct

# The regular tetrahedron of edge 2 sqrt(2) (../tetrahedron.off).
TET_POINTS = [(1, 1, 1), (1, -1, -1), (-1, 1, -1), (-1, -1, 1)]
TET_FACES = [(0, 1, 2), (0, 3, 1), (0, 2, 3), (1, 3, 2)]


def off(points, faces, header="OFF"):
    lines = [header, "%d %d 0" % (len(points), len(faces))]
    lines += ["%r %r %r" % tuple(map(float, p)) for p in points]
    lines += ["3 %d %d %d" % f for f in faces]
    return "\n".join(lines) + "\n"


def write(name, content):
    with open(name, "wb") as f:
        f.write(content.encode() if isinstance(content, str) else content)


def ply_binary(points, faces, vertex_type="f", count_type="B", index_type="i", vertex_count=None):
    names = {"f": "float", "d": "double", "B": "uchar", "I": "uint", "i": "int"}
    header = ("ply\nformat binary_little_endian 1.0\nelement vertex %d\n"
              "property %s x\nproperty %s y\nproperty %s z\n"
              "element face %d\nproperty list %s %s vertex_indices\nend_header\n"
              % (len(points) if vertex_count is None else vertex_count, names[vertex_type], names[vertex_type],
                 names[vertex_type], len(faces), names[count_type], names[index_type]))
    body = b"".join(struct.pack("<3" + vertex_type, *p) for p in points)
    for f in faces:
        body += struct.pack("<" + count_type, len(f)) + struct.pack("<%d%s" % (len(f), index_type), *f)
    return header.encode() + body


def stl_binary(points, faces, count=None):
    body = b""
    for f in faces:
        body += struct.pack("<3f", 0, 0, 0)
        for i in f:
            body += struct.pack("<3f", *points[i])
        body += struct.pack("<H", 0)
    return b"solid binary STL header".ljust(80, b" ") + struct.pack("<I", len(faces) if count is None else count) + body


def stl_ascii(points, faces, coordinate=lambda x: "%r" % float(x)):
    out = ["solid tetrahedron"]
    for f in faces:
        out += ["  facet normal 0 0 0", "    outer loop"]
        out += ["      vertex %s %s %s" % tuple(coordinate(x) for x in points[i]) for i in f]
        out += ["    endloop", "  endfacet"]
    return "\n".join(out + ["endsolid tetrahedron"]) + "\n"


def obj(points, faces, face_format="%d %d %d"):
    return "".join("v %r %r %r\n" % tuple(map(float, p)) for p in points) + \
           "".join(("f " + face_format + "\n") % tuple(i + 1 for i in f) for f in faces)


# --- answered --------------------------------------------------------------
# Two tetrahedra sharing vertex 0 (the second is the first reflected through it).
pinched = TET_POINTS + [(1, 3, 3), (3, 1, 3), (3, 3, 1)]
write("pinched_tetrahedra.off", off(pinched, TET_FACES + [(0, 5, 4), (0, 4, 6), (0, 6, 5), (4, 5, 6)]))
# The tetrahedron with face 1 reversed: (0, 1, 3) instead of (0, 3, 1).
write("flipped_face.off", off(TET_POINTS, [TET_FACES[0], (0, 1, 3)] + TET_FACES[2:]))
# A tetrahedron, a separate triangle and an isolated vertex.
write("components.off", off(TET_POINTS + [(5, 0, 0), (6, 0, 0), (5, 1, 0), (0, 9, 9)], TET_FACES + [(4, 5, 6)]))
# A zero-area face: (0, 1, 2) with 2 on the segment 01, below the triangles (0, 2, 3), (2, 1, 3).
write("zero_area_face.off", off([(0, 0, 0), (2, 0, 0), (1, 0, 0), (1, 1, 0)], [(0, 1, 2), (0, 2, 3), (2, 1, 3)]))
# The tetrahedron in every format.
write("tetrahedron.obj", obj(TET_POINTS, TET_FACES, "%d/1/%d %d//%d %d" if False else "%d %d %d"))
# x y z w on one vertex, x y z r g b on another.
write("tetrahedron_w_colours.obj", obj(TET_POINTS, TET_FACES).replace("v 1.0 1.0 1.0", "v 1.0 1.0 1.0 1.0")
                                   .replace("v -1.0 -1.0 1.0", "v -1.0 -1.0 1.0 0.5 0.25 1"))
write("tetrahedron_refs.obj", "# v/vt/vn references and relative indices\n" + obj(TET_POINTS, [])
      + "vt 0 0\nvn 0 0 1\ng tet\nusemtl none\nf 1/1/1 2/1/1 3/1/1\nf -4//1 -1//1 -3//1\nf 1 3 4\nf -3 -1 -2\n")
write("tetrahedron_ascii.ply", "ply\nformat ascii 1.0\ncomment the tetrahedron\nelement vertex 4\n"
      "property double x\nproperty double y\nproperty double z\nproperty uchar red\n"
      "element face 4\nproperty list uchar int vertex_indices\nend_header\n"
      + "".join("%r %r %r 7\n" % tuple(map(float, p)) for p in TET_POINTS)
      + "".join("3 %d %d %d\n" % f for f in TET_FACES))
write("tetrahedron_binary.ply", ply_binary(TET_POINTS, TET_FACES))
write("tetrahedron_ascii.stl", stl_ascii(TET_POINTS, TET_FACES))
write("tetrahedron_binary.stl", stl_binary(TET_POINTS, TET_FACES))
write("tetrahedron_colors.off", "# comments anywhere\nCOFF # and colours\n4 4 6\n"
      + "".join("%r %r %r 0.5 0.5 0.5 1#grey\n" % tuple(map(float, p)) for p in TET_POINTS)
      + "\n".join("3 %d %d %d 255 0 0" % f for f in TET_FACES))

# --- refused ---------------------------------------------------------------
write("moebius.off", off([(math.cos(i * 1.2566), math.sin(i * 1.2566), 0.1 * i) for i in range(5)],
                         [(0, 1, 2), (1, 2, 3), (2, 3, 4), (3, 4, 0), (4, 0, 1)]))
write("degenerate_face.off", off(TET_POINTS, [TET_FACES[0], (0, 0, 1)] + TET_FACES[2:]))
tet = off(TET_POINTS, TET_FACES)
write("off_faces_2e9.off", tet.replace("4 4 0", "4 2000000000 0"))
write("off_faces_2e8.off", tet.replace("4 4 0", "4 200000000 0"))
write("off_vertices_1e19.off", tet.replace("4 4 0", "10000000000000000000 4 0"))
write("off_vertices_1e23.off", tet.replace("4 4 0", "100000000000000000000000 4 0"))
write("off_hex_coordinate.off", tet.replace("-1.0 1.0 -1.0", "-1.0 0x1p0 -1.0"))
write("off_vertices_on_one_line.off", tet.replace("1.0 -1.0 -1.0\n-1.0 1.0 -1.0", "1.0 -1.0 -1.0 -1.0 1.0 -1.0"))
write("off_index_overflow.off", tet.replace("3 0 3 1", "3 0 3 18446744073709551616"))
write("off_index_fraction.off", tet.replace("3 0 3 1", "3 0 3.7 1"))
write("off_index_negative.off", tet.replace("3 0 3 1", "3 0 -3 1"))
write("off_index_out_of_range.off", tet.replace("3 0 3 1", "3 0 3 4"))
write("off_nan.off", tet.replace("-1.0 1.0 -1.0", "-1.0 nan -1.0"))
write("off_inf.off", tet.replace("-1.0 1.0 -1.0", "-1.0 inf -1.0"))
write("off_coordinate_overflow.off", tet.replace("-1.0 1.0 -1.0", "-1.0 1e999 -1.0"))
write("off_binary.off", "OFF BINARY\n")
write("off_truncated.off", tet[:tet.index("3 0 2 3")])
write("off_trailing.off", tet + "3 0 1 2\n")
write("off_counts_fraction.off", tet.replace("4 4 0", "4 4.5 0"))
write("off_no_header.off", tet.replace("OFF\n", ""))
write("ply_faces_2e9.ply", open("tetrahedron_ascii.ply").read().replace("element face 4", "element face 2000000000"))
write("ply_binary_vertices_4e9.ply", ply_binary(TET_POINTS, TET_FACES, vertex_count=4000000000))
write("ply_binary_nan.ply", ply_binary([TET_POINTS[0], (float("nan"), 1, -1)] + TET_POINTS[2:], TET_FACES))
write("ply_binary_list_huge.ply", ply_binary(TET_POINTS, [(0, 1, 2)], count_type="I").replace(
    struct.pack("<I", 3), struct.pack("<I", 0xFFFFFFFF)))
write("ply_binary_index_out_of_range.ply", ply_binary(TET_POINTS, [(0, 1, 2), (0, 3, 9)] + TET_FACES[2:]))
write("ply_binary_index_negative.ply", ply_binary(TET_POINTS, [(0, 1, 2), (0, 3, -1)] + TET_FACES[2:]))
write("ply_index_fraction.ply", open("tetrahedron_ascii.ply").read().replace("3 0 3 1\n", "3 0 3.7 1\n"))
write("ply_index_overflow.ply", open("tetrahedron_ascii.ply").read().replace("3 0 3 1\n", "3 0 18446744073709551616 1\n"))
write("ply_binary_trailing.ply", ply_binary(TET_POINTS, TET_FACES) + b"\0\0\0\0")
write("ply_nul_element_name.ply", b"ply\nformat ascii 1.0\nelement \0bad 2000000000\nproperty float x\nend_header\n")
write("stl_binary_count_2e9.stl", stl_binary(TET_POINTS, TET_FACES, count=2000000000))
write("stl_binary_nan.stl", stl_binary([TET_POINTS[0], (float("nan"), 1, -1)] + TET_POINTS[2:], TET_FACES))
write("stl_ascii_inf.stl", stl_ascii(TET_POINTS, TET_FACES, lambda x: "inf" if x == -1 else "%r" % float(x)))
write("obj_index_overflow.obj", obj(TET_POINTS, TET_FACES).replace("f 1 4 2", "f 1 4 18446744073709551617"))
write("obj_index_fraction.obj", obj(TET_POINTS, TET_FACES).replace("f 1 4 2", "f 1 4.7 2"))
write("obj_index_zero.obj", obj(TET_POINTS, TET_FACES).replace("f 1 4 2", "f 1 4 0"))
write("obj_index_out_of_range.obj", obj(TET_POINTS, TET_FACES).replace("f 1 4 2", "f 1 4 5"))
write("obj_nan.obj", obj(TET_POINTS, TET_FACES).replace("v -1.0 1.0 -1.0", "v -1.0 nan -1.0"))
# Edges of length 1 in a mesh 1e200 across: their squares relative to its size would underflow.
write("edge_too_short_to_square.off", off([(0, 0, 0), (1, 0, 0), (0, 1, 0), (1e200, 0, 0)], [(0, 1, 2), (1, 3, 2)]))
# Found by fuzzing (an OBJ with junk on its vertex lines): a fan of faces 3.6e17 long around a cluster
# 60 across; with double the distances came out 20 % short of MPFR's, below the straight line, until
# such edges were measured from their ends in the cluster.
LONG_FAN_POINTS = [
    (42.955100000020003, 34.579099994907004, 10.841098785), (43.258897859809998, 34.808495441829997, 10.833141261530001),
    (43.011157279560003, 68.692079874719994, 10.836392459340001), (43.0896664833, 54.624109919710001, 10.817997400019999),
    (43.048813420400002, 34.48220500395, 10.816795812960001), (42.755100000002003, 34.691039937355001, 10.83639245),
    (43.258897859809998, 3.4808945441829997, 10.833141263530001), (46.011157206750902, 0.39462079874709999, 10.836392459240001),
    (43.0896664833, 3420461.9919710001, 10001), (42.955100000002005, 5.5790999997400021, 10.841098785),
    (43.258897859809998, 3.6480894544183002e+17, 10.833141263530001), (43.011157206750902, 7, 9)]
LONG_FAN_FACES = [(4, 1, 6), (6, 2, 3), (5, 8, 6), (10, 4, 6), (11, 10, 7), (10, 0, 4), (6, 8, 7), (10, 6, 7),
                        (10, 11, 9), (3, 5, 6)]
write("long_fan_round_a_cluster.off", off(LONG_FAN_POINTS, LONG_FAN_FACES))
# Two needles 2e17 long glued along their long edge, their apexes 24 apart across its middle: no frame from
# a vertex places them to better than 16, and the distance between them comes out 20 for 24.4, below the
# straight line: refused.
write("needles_across_their_long_edge.off",
      off([(7, 10, 0), (-1e17, 0, 0), (1e17, 0, 0), (-7, -10, 0)], [(1, 2, 0), (2, 1, 3)]))
write("obj_vertex_junk.obj", obj(TET_POINTS, TET_FACES).replace("v -1.0 1.0 -1.0", "v -1.0 1.0 -1.0 x1"))
write("obj_vertex_too_many.obj", obj(TET_POINTS, TET_FACES).replace("v -1.0 1.0 -1.0", "v -1.0 1.0 -1.0 1 2"))
