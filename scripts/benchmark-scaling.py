#!/usr/bin/python3
"""Time and memory against mesh size: vtp_benchmark over CGAL's data set and
its Loop subdivisions, one table (CSV) and one picture (PNG, log-log).

Runs, for each mesh and each subdivision level,

    build/bin/vtp_benchmark MESH --loop L --no-smsp --sources 0 --batch 0 --repeat R

pinned to one core when `taskset` is there (--cpu), and reads its main
table: this package's default propagation (windows recorded for surface
queries) and its vertex-only one (`record_windows(false)`), each with the
memory the object holds, and CGAL's Heat_method_3 (direct, its
factorisation included).  Needs only Debian's python3-matplotlib (hence
/usr/bin/python3).

    scripts/benchmark-scaling.py [--build B] [--meshes M...] [--levels L...]
        [--repeat R] [--cpu C] [--csv FILE] [--output PNG]

The defaults draw doc/Surface_mesh_vtp_geodesic/fig/scaling.png, the
picture of the manual's Benchmarks section.
"""

import argparse
import csv
import os
import re
import shutil
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
MESHES = ["elephant.off", "armadillo.off", "bunny00.off", "refined_elephant.off"]
COLUMNS = ["mesh", "loop", "faces", "default_s", "vertex_only_s", "heat_s", "default_MB", "vertex_only_MB",
           "windows_propagated"]


def measure(benchmark, mesh, level, repeat, cpu):
    command = [benchmark, mesh, "--loop", str(level), "--no-smsp", "--sources", "0", "--batch", "0",
               "--repeat", str(repeat)]
    if cpu is not None and shutil.which("taskset"):
        command = ["taskset", "-c", str(cpu)] + command
    out = subprocess.run(command, check=True, capture_output=True, text=True).stdout
    faces = int(re.search(r"(\d+) faces", out).group(1))
    row = {"mesh": os.path.basename(mesh), "loop": level, "faces": faces}
    for line in out.splitlines():
        fields = line.split()
        if line.startswith("Surface_mesh_vtp_geodesic "):
            row["default_s"], row["default_MB"] = float(fields[1]), float(fields[6])
            row["windows_propagated"] = int(fields[4])
        elif line.startswith("  record_windows(false)"):
            row["vertex_only_s"], row["vertex_only_MB"] = float(fields[1]), float(fields[6])
        elif line.startswith("Heat_method_3"):
            row["heat_s"] = float(fields[2])
    missing = [c for c in COLUMNS if c not in row]
    if missing:
        sys.exit("benchmark-scaling: no %s in the output of %s" % (", ".join(missing), " ".join(command)))
    return row


def draw(rows, output):
    rows = sorted(rows, key=lambda r: r["faces"])
    faces = [r["faces"] for r in rows]
    figure, (time_axes, memory_axes) = plt.subplots(1, 2, figsize=(11, 4.4))
    for key, label, style in [("default_s", "VTP, default (windows recorded)", "o-"),
                              ("vertex_only_s", "VTP, vertex distances only", "s-"),
                              ("heat_s", "Heat_method_3 (approximate)", "^--")]:
        time_axes.plot(faces, [r[key] for r in rows], style, label=label)
    for key, label, style in [("default_MB", "VTP, default (windows recorded)", "o-"),
                              ("vertex_only_MB", "VTP, vertex distances only", "s-")]:
        memory_axes.plot(faces, [r[key] for r in rows], style, label=label)
    for axes, ylabel in [(time_axes, "time (s), one thread, source vertex 0"),
                         (memory_axes, "memory held by the object (MB)")]:
        axes.set_xscale("log")
        axes.set_yscale("log")
        axes.set_xlabel("faces")
        axes.set_ylabel(ylabel)
        axes.grid(True, which="both", alpha=0.3)
        axes.legend(fontsize=8)
    time_axes.set_title("Time against size")
    memory_axes.set_title("Memory against size")
    figure.tight_layout()
    figure.savefig(output, dpi=100)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--build", default=os.path.join(ROOT, "build"))
    parser.add_argument("--meshes", nargs="+", default=None,
                        help="mesh files (default: %s of the build's CGAL data)" % " ".join(MESHES))
    parser.add_argument("--levels", nargs="+", type=int, default=[0, 1, 2])
    parser.add_argument("--max-faces", type=int, default=1000000, help="skip larger subdivisions")
    parser.add_argument("--repeat", type=int, default=2)
    parser.add_argument("--cpu", type=int, default=1, help="core to pin to (-1: none)")
    parser.add_argument("--csv", default="-")
    parser.add_argument("--output", default=os.path.join(ROOT, "doc", "Surface_mesh_vtp_geodesic", "fig", "scaling.png"))
    args = parser.parse_args()

    benchmark = os.path.join(args.build, "bin", "vtp_benchmark")
    data = os.path.join(args.build, "cgal-data", "data", "meshes")
    meshes = args.meshes or [os.path.join(data, m) for m in MESHES]
    cpu = None if args.cpu < 0 else args.cpu
    rows = []
    out = sys.stdout if args.csv == "-" else open(args.csv, "w", newline="")
    writer = csv.DictWriter(out, fieldnames=COLUMNS)
    writer.writeheader()
    for mesh in meshes:
        faces = None
        for level in sorted(args.levels):
            if faces is not None and faces * 4 ** level > args.max_faces:
                break
            row = measure(benchmark, mesh, level, args.repeat, cpu)
            faces = row["faces"] // 4 ** level
            rows.append(row)
            writer.writerow(row)
            out.flush()
    draw(rows, args.output)
    print("wrote %s" % args.output, file=sys.stderr)


if __name__ == "__main__":
    main()
