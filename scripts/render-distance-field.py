#!/usr/bin/python3
"""Draws a mesh coloured by its exact geodesic distance field, with isolines.

Runs the command-line tool of a build,

    build/bin/vtp_geodesic_distances MESH --source S --output-ply F.ply
        --isolines N --isolines-output F.polylines

and draws its outputs: each face shaded by a light and coloured by the mean
distance of its corners, the isolines on top, hidden where the surface hides
them (faces and isoline segments are painted from back to front in one
collection, the segments a little in front of their faces).  Needs only
Debian's python3-matplotlib (hence /usr/bin/python3); no network.

    scripts/render-distance-field.py [--tool T] [--mesh M] [--source S]
        [--isolines N] [--view ELEV AZIM] [--output PNG]

The defaults draw doc/Surface_mesh_vtp_geodesic/fig/distance_field.png, the
package picture of the README and the manual, from CGAL's elephant.off.
"""

import argparse
import math
import os
import struct
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import PolyCollection  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

PLY_TYPES = {"char": "b", "int8": "b", "uchar": "B", "uint8": "B", "short": "h", "int16": "h",
             "ushort": "H", "uint16": "H", "int": "i", "int32": "i", "uint": "I", "uint32": "I",
             "float": "f", "float32": "f", "double": "d", "float64": "d"}


def read_ply(path):
    """Vertices (n x 3), faces (m x 3) and the vertex property 'distance' of a PLY file
    (ascii or binary_little_endian), as the tool writes it."""
    with open(path, "rb") as f:
        if f.readline().strip() != b"ply":
            raise ValueError(path + " is not a PLY file")
        fmt, elements = None, []
        while True:
            words = f.readline().decode("ascii").split()
            if not words:
                continue
            if words[0] == "format":
                fmt = words[1]
            elif words[0] == "element":
                elements.append((words[1], int(words[2]), []))
            elif words[0] == "property":
                elements[-1][2].append(words[1:])
            elif words[0] == "end_header":
                break
        data = {}
        if fmt == "ascii":
            tokens = f.read().split()
            pos = 0
            for name, count, props in elements:
                rows = []
                for _ in range(count):
                    row = []
                    for p in props:
                        if p[0] == "list":
                            n = int(tokens[pos])
                            row.append([float(t) for t in tokens[pos + 1:pos + 1 + n]])
                            pos += 1 + n
                        else:
                            row.append(float(tokens[pos]))
                            pos += 1
                    rows.append(row)
                data[name] = (props, rows)
        elif fmt == "binary_little_endian":
            for name, count, props in elements:
                rows = []
                for _ in range(count):
                    row = []
                    for p in props:
                        if p[0] == "list":
                            c = PLY_TYPES[p[1]]
                            (n,) = struct.unpack("<" + c, f.read(struct.calcsize(c)))
                            t = PLY_TYPES[p[2]]
                            row.append(list(struct.unpack("<%d%s" % (n, t), f.read(n * struct.calcsize(t)))))
                        else:
                            t = PLY_TYPES[p[0]]
                            row.append(struct.unpack("<" + t, f.read(struct.calcsize(t)))[0])
                    rows.append(row)
                data[name] = (props, rows)
        else:
            raise ValueError("unsupported PLY format " + str(fmt))
    vprops, vrows = data["vertex"]
    names = [p[-1] for p in vprops]
    v = np.array(vrows, dtype=float)
    points = v[:, [names.index("x"), names.index("y"), names.index("z")]]
    distance = v[:, names.index("distance")]
    faces = np.array([[int(i) for i in row[0]] for row in data["face"][1]], dtype=int)
    if faces.ndim != 2 or faces.shape[1] != 3:
        raise ValueError(path + " is not a triangle mesh")
    return points, faces, distance


def read_polylines(path):
    """CGAL's polylines format: 'N x1 y1 z1 ... xN yN zN' per line."""
    lines = []
    with open(path) as f:
        for text in f:
            t = text.split()
            if not t:
                continue
            n = int(t[0])
            lines.append(np.array([float(x) for x in t[1:1 + 3 * n]]).reshape(n, 3))
    return lines


def view_rotation(elevation, azimuth):
    """Rows: the screen's x and y axes and the direction towards the viewer."""
    e, a = math.radians(elevation), math.radians(azimuth)
    towards_viewer = np.array([math.cos(e) * math.cos(a), math.cos(e) * math.sin(a), math.sin(e)])
    right = np.cross([0.0, 0.0, 1.0], towards_viewer)
    right /= np.linalg.norm(right)
    up = np.cross(towards_viewer, right)
    return np.array([right, up, towards_viewer])


def render(points, faces, distance, polylines, output, elevation, azimuth, up_axis, title):
    # The mesh's up axis becomes z (a rotation: a cyclic permutation of the
    # axes, or a half-turn for a negative axis).
    order = {"x": [1, 2, 0], "y": [2, 0, 1], "z": [0, 1, 2]}[up_axis[-1]]
    sign = np.array([-1.0, 1.0, -1.0]) if up_axis.startswith("-") else np.ones(3)
    points = points[:, order] * sign
    polylines = [p[:, order] * sign for p in polylines]
    center = 0.5 * (points.min(axis=0) + points.max(axis=0))
    diagonal = float(np.linalg.norm(points.max(axis=0) - points.min(axis=0)))
    rotation = view_rotation(elevation, azimuth)
    screen = (points - center) @ rotation.T          # x, y on screen; z towards the viewer

    reachable = distance >= 0
    largest = float(distance[reachable].max())
    corners = screen[faces]                              # m x 3 x 3
    normals = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
    normals /= np.maximum(np.linalg.norm(normals, axis=1, keepdims=True), 1e-300)
    light = np.array([-0.35, 0.55, 0.76])
    light /= np.linalg.norm(light)
    shade = 0.38 + 0.62 * np.clip(np.abs(normals @ light), 0, 1) ** 0.8
    face_distance = distance[faces].mean(axis=1)
    colormap = plt.get_cmap("viridis")
    colours = colormap(np.clip(face_distance / largest, 0, 1))
    colours[:, :3] *= shade[:, None]
    colours[~reachable[faces].all(axis=1)] = (0.6, 0.6, 0.6, 1)

    items, depths, face_colours, edge_colours, widths = [], [], [], [], []
    for k in range(len(faces)):
        items.append(corners[k, :, :2])
        depths.append(corners[k, :, 2].mean())
        face_colours.append(colours[k])
        edge_colours.append(colours[k])       # hides the cracks between faces
        widths.append(0.3)
    lift = 6e-3 * diagonal                    # isolines just in front of their faces
    for line in polylines:
        s = (line - center) @ rotation.T
        for a, b in zip(s[:-1], s[1:]):
            items.append(np.array([a[:2], b[:2]]))
            depths.append(0.5 * (a[2] + b[2]) + lift)
            face_colours.append((0, 0, 0, 0))
            edge_colours.append((1, 1, 1, 0.95))
            widths.append(0.9)
    back_to_front = np.argsort(depths, kind="stable")
    collection = PolyCollection([items[i] for i in back_to_front], closed=False,
                                facecolors=[face_colours[i] for i in back_to_front],
                                edgecolors=[edge_colours[i] for i in back_to_front],
                                linewidths=[widths[i] for i in back_to_front])

    lo, hi = screen[:, :2].min(axis=0), screen[:, :2].max(axis=0)
    aspect = (hi[0] - lo[0]) / (hi[1] - lo[1])
    figure, axes = plt.subplots(figsize=(min(8.0, max(4.5, 5.0 * aspect + 1.4)), 5.0), dpi=100)
    axes.add_collection(collection)
    pad = 0.03 * (hi - lo).max()
    axes.set_xlim(lo[0] - pad, hi[0] + pad)
    axes.set_ylim(lo[1] - pad, hi[1] + pad)
    axes.set_aspect("equal")
    axes.axis("off")
    bar = figure.colorbar(plt.cm.ScalarMappable(norm=plt.Normalize(0, largest), cmap=colormap),
                          ax=axes, fraction=0.035, pad=0.01)
    bar.set_label("geodesic distance")
    if title:
        axes.set_title(title, fontsize=10)
    figure.tight_layout()
    figure.savefig(output, dpi=100)
    plt.close(figure)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--tool", default=os.path.join(ROOT, "build", "bin", "vtp_geodesic_distances"))
    parser.add_argument("--mesh", default=os.path.join(ROOT, "examples", "Surface_mesh_vtp_geodesic", "data",
                                                       "elephant.off"))
    parser.add_argument("--source", default="0", help="as the tool takes it: V, f:F:b0,b1,b2 or e:H:t")
    parser.add_argument("--isolines", type=int, default=14)
    parser.add_argument("--view", type=float, nargs=2, default=(15.0, 60.0), metavar=("ELEV", "AZIM"),
                        help="elevation and azimuth of the viewer, in degrees")
    parser.add_argument("--up", choices=("x", "y", "z", "-x", "-y", "-z"), default="y",
                        help="the mesh's up axis")
    parser.add_argument("--title", default=None)
    parser.add_argument("--output", default=os.path.join(ROOT, "doc", "Surface_mesh_vtp_geodesic", "fig",
                                                         "distance_field.png"))
    args = parser.parse_args()
    if not os.access(args.tool, os.X_OK):
        sys.exit("render-distance-field: no tool at %s (build it: cmake --build build --target "
                 "vtp_geodesic_distances)" % args.tool)
    with tempfile.TemporaryDirectory() as work:
        ply, polylines = os.path.join(work, "field.ply"), os.path.join(work, "field.polylines")
        subprocess.run([args.tool, args.mesh, "--source", args.source, "--output-ply", ply,
                        "--isolines", str(args.isolines), "--isolines-output", polylines], check=True)
        points, faces, distance = read_ply(ply)
        lines = read_polylines(polylines)
    if not lines:
        sys.exit("render-distance-field: the tool wrote no isoline")
    title = args.title if args.title is not None else "%s, source %s: exact geodesic distance, %d isolines" % (
        os.path.basename(args.mesh), args.source, args.isolines)
    os.makedirs(os.path.dirname(os.path.abspath(args.output)), exist_ok=True)
    render(points, faces, distance, lines, args.output, args.view[0], args.view[1], args.up, title)
    print("render-distance-field: %s (%d faces, %d isolines, %.0f KB)" % (
        args.output, len(faces), len(lines), os.path.getsize(args.output) / 1024))


if __name__ == "__main__":
    main()
