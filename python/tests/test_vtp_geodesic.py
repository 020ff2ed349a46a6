"""Tests of the Python module vtp_geodesic.

Run by ctest (label unit) or scripts/ci/python-tests.sh, with Debian's Python:

    PYTHONPATH=build/python SMVG_CLI_TOOL=build/bin/vtp_geodesic_distances \
    SMVG_CGAL_MESHES_DIR=build/cgal-data/data/meshes /usr/bin/python3 -m pytest python/tests

SMVG_CLI_TOOL and SMVG_CGAL_MESHES_DIR default to the build tree the module was
imported from; SMVG_README to the repository's README.md.
"""

import contextlib
import io
import math
import os
import re
import subprocess
import threading
import time

import numpy as np
import pytest

import vtp_geodesic

HERE = os.path.dirname(os.path.abspath(__file__))
BUILD = os.path.dirname(os.path.dirname(os.path.abspath(vtp_geodesic.__file__)))
CLI_TOOL = os.environ.get("SMVG_CLI_TOOL", os.path.join(BUILD, "bin", "vtp_geodesic_distances"))
MESHES_DIR = os.environ.get("SMVG_CGAL_MESHES_DIR", os.path.join(BUILD, "cgal-data", "data", "meshes"))
README = os.environ.get("SMVG_README", os.path.join(HERE, "..", "..", "README.md"))


def read_off(path):
    """V and F of a triangle OFF file (no colours, '#' comments)."""
    with open(path) as f:
        words = [w for line in f for w in line.split("#", 1)[0].split()]
    assert words[0] == "OFF", path
    nv, nf = int(words[1]), int(words[2])
    at = 4
    V = np.array(words[at:at + 3 * nv], dtype=float).reshape(nv, 3)
    at += 3 * nv
    F = np.empty((nf, 3), dtype=np.int64)
    for j in range(nf):
        assert words[at] == "3", "%s: face %d is not a triangle" % (path, j)
        F[j] = [int(w) for w in words[at + 1:at + 4]]
        at += 4
    return V, F


def cgal_mesh(name):
    path = os.path.join(MESHES_DIR, name)
    if not os.path.exists(path):
        pytest.skip("CGAL's data set is not extracted at %s (configure the build)" % MESHES_DIR)
    return path, read_off(path)


def diagonal(V):
    return float(np.linalg.norm(V.max(axis=0) - V.min(axis=0)))


def cli_distances(mesh_path, args, tmp_path):
    if not os.path.exists(CLI_TOOL):
        pytest.skip("the command-line tool is not built at %s" % CLI_TOOL)
    out = tmp_path / "distances.txt"
    subprocess.run([CLI_TOOL, mesh_path, *args, "--output", str(out)], check=True, capture_output=True)
    return np.array([math.inf if line == "inf" else float(line) for line in out.read_text().split()])


def assert_distances_match(d, ref, tolerance):
    assert d.dtype == np.float64 and d.shape == ref.shape
    assert np.array_equal(np.isinf(d), np.isinf(ref)), "reachability differs"
    finite = np.isfinite(ref)
    worst = np.max(np.abs(d[finite] - ref[finite]), initial=0.0)
    assert worst <= tolerance, "distances differ by %g (tolerance %g)" % (worst, tolerance)


def tetrahedron():
    V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], dtype=float)
    F = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    return V, F


def flat_grid(n=21):
    """The square [-1, 1]^2 in the plane z = 0, n x n vertices, two triangles per cell."""
    xs = np.linspace(-1, 1, n)
    V = np.array([[x, y, 0.0] for y in xs for x in xs])
    F = []
    for j in range(n - 1):
        for i in range(n - 1):
            a, b, c, d = j * n + i, j * n + i + 1, (j + 1) * n + i + 1, (j + 1) * n + i
            F += [[a, b, c], [a, c, d]]
    return V, np.array(F)


def path_length(points):
    return float(np.sum(np.linalg.norm(np.diff(points, axis=0), axis=1)))


# ---------------------------------------------------------------------------
# Against the command-line tool

@pytest.mark.parametrize("name", ["elephant.off", "elephant-with-holes.off"])
def test_distances_match_the_command_line_tool(name, tmp_path):
    path, (V, F) = cgal_mesh(name)
    tolerance = 1e-12 * diagonal(V)
    cases = [
        (["--source", "0"], 0),
        (["--source", "0", "--source", "500", "--source", "f:100:0.2,0.3,0.5"], [0, 500, (100, (0.2, 0.3, 0.5))]),
        (["--source", "f:7:0.6,0.4,0"], (7, (0.6, 0.4, 0.0))),   # a point of an edge
    ]
    solver = vtp_geodesic.Solver(V, F)
    for args, sources in cases:
        ref = cli_distances(path, args, tmp_path)
        assert_distances_match(vtp_geodesic.distances(V, F, sources), ref, tolerance)
        assert_distances_match(solver.distances(sources), ref, tolerance)
    # A bounded propagation: the same cut as the tool's.
    bound = 0.3 * np.max(ref[np.isfinite(ref)])
    ref = cli_distances(path, ["--source", "0", "--max-distance", "%.17g" % bound], tmp_path)
    assert np.isinf(ref).any() and np.isfinite(ref).any()
    assert_distances_match(vtp_geodesic.distances(V, F, 0, max_distance=bound), ref, tolerance)
    assert_distances_match(solver.distances(0, max_distance=bound), ref, tolerance)


def test_max_distance_keeps_exact_distances_within_and_stops_early():
    _, (V, F) = cgal_mesh("elephant.off")
    solver = vtp_geodesic.Solver(V, F)
    full = solver.distances(0)
    full_windows = solver.stats()["windows_propagated"]
    bound = 0.25 * np.max(full)
    bounded = solver.distances(0, max_distance=bound)
    within = full <= bound
    assert within.any() and not within.all()
    assert np.array_equal(bounded[within], full[within])
    assert np.isinf(bounded[~within]).all()
    assert solver.stats()["windows_propagated"] < full_windows / 2
    # Beyond the bound, points of faces are unreachable too.
    far = int(np.argmax(full))
    face = int(np.nonzero((F == far).any(axis=1))[0][0])
    corner = [1.0 if v == far else 0.0 for v in F[face]]
    assert math.isinf(solver.distance_at(face, corner))
    assert solver.path(far).shape == (0, 3)


# ---------------------------------------------------------------------------
# Every method

def test_every_method_on_a_real_mesh():
    _, (V, F) = cgal_mesh("elephant.off")
    tolerance = 1e-12 * diagonal(V)
    solver = vtp_geodesic.Solver(V, F)
    assert (solver.number_of_vertices, solver.number_of_faces) == (len(V), len(F))
    face_source = (100, (0.2, 0.3, 0.5))
    d = solver.distances([0, face_source])
    assert d[0] == 0
    source_point = np.array([0.2, 0.3, 0.5]) @ V[F[100]]
    one = vtp_geodesic.distances(V, F, 0)
    other = vtp_geodesic.distances(V, F, face_source)
    assert_distances_match(d, np.minimum(one, other), tolerance)

    # distance_at: at a corner it is the vertex's distance; inside, between
    # the Euclidean distance to the nearest source and more.
    f = 2000
    for k in range(3):
        b = [0.0, 0.0, 0.0]
        b[k] = 1.0
        assert solver.distance_at(f, b) == d[F[f][k]]
    q = np.array([0.1, 0.6, 0.3]) @ V[F[f]]
    dq = solver.distance_at(f, (0.1, 0.6, 0.3))
    assert dq >= min(np.linalg.norm(q - V[0]), np.linalg.norm(q - source_point)) - tolerance

    # path: from the target to its nearest source, as long as the distance.
    for target, start, length in [(2500, V[2500], d[2500]), ((f, (0.1, 0.6, 0.3)), q, dq)]:
        p = solver.path(target)
        assert p.dtype == np.float64 and p.ndim == 2 and p.shape[1] == 3 and len(p) >= 2
        assert np.linalg.norm(p[0] - start) <= tolerance
        assert min(np.linalg.norm(p[-1] - V[0]), np.linalg.norm(p[-1] - source_point)) <= tolerance
        assert abs(path_length(p) - length) <= 1e-12 * length
    assert len(solver.path(0)) == 1   # a source vertex: the point itself

    # nearest_source: the single source that is nearer, where they do not tie.
    nearest = solver.nearest_source()
    assert nearest.dtype == np.int64 and nearest.shape == (len(V),)
    clear = np.abs(one - other) > 1e-9
    assert np.array_equal(nearest[clear], np.where(one < other, 0, 1)[clear])

    # isolines: one level gives polylines, several one list per level.
    lines = solver.isolines(0.2)
    assert lines and all(isinstance(l, np.ndarray) and l.ndim == 2 and l.shape[1] == 3 for l in lines)
    several = solver.isolines([0.2, 0.4, -1.0])
    assert len(several) == 3 and several[2] == []
    assert len(several[0]) == len(lines)
    assert all(np.array_equal(a, b) for a, b in zip(several[0], lines))
    assert several[1]

    stats = solver.stats()
    for key in ["windows_propagated", "peak_live_windows", "recorded_windows", "vertices_popped",
                "pruned_rule_1", "pruned_rule_2", "pruned_rule_3", "pruned_vertex_check",
                "preprocessing_time_s", "propagation_time_s", "memory_bytes"]:
        assert key in stats, key
    assert stats["windows_propagated"] > 0 and stats["recorded_windows"] > 0 and stats["memory_bytes"] > 0


def test_flat_grid_distances_paths_and_isolines_are_euclidean():
    V, F = flat_grid()
    centre = (len(V) - 1) // 2
    assert np.array_equal(V[centre], [0, 0, 0])
    solver = vtp_geodesic.Solver(V, F)
    d = solver.distances(centre)
    assert np.max(np.abs(d - np.linalg.norm(V, axis=1))) <= 1e-14
    for line in solver.isolines(0.5):
        assert np.max(np.abs(np.linalg.norm(line, axis=1) - 0.5)) <= 1e-12
    q = np.array([0.2, 0.3, 0.5]) @ V[F[0]]
    p = solver.path((0, (0.2, 0.3, 0.5)))
    assert np.array_equal(p[0], q) and np.array_equal(p[-1], V[centre])
    assert abs(path_length(p) - np.linalg.norm(q)) <= 1e-14
    assert np.max(np.abs(np.cross(p, q)[:, 2])) <= 1e-15   # a straight segment


def test_sources_may_be_mixed_and_given_as_numpy_values():
    V, F = tetrahedron()
    d = vtp_geodesic.distances(V, F, np.array([1, 2]))
    assert np.array_equal(d, vtp_geodesic.distances(V, F, [np.int64(1), 2]))
    assert d[1] == d[2] == 0 and d[3] == pytest.approx(math.sqrt(2))
    mixed = vtp_geodesic.distances(V, F, [(3, np.array([1.0, 0.0, 0.0])), 2])
    assert mixed[1] == 0 and mixed[2] == 0   # the corner (1, 0, 0) of face 3 is vertex 1
    solver = vtp_geodesic.Solver(V, F)
    solver.distances([3, 3, 0])   # a source given twice counts at its first position
    assert list(solver.nearest_source()) == [2, 2, 2, 0]


@pytest.mark.parametrize("threads", [1, 2, 0])
def test_distance_matrix_rows_equal_single_runs_bit_for_bit(threads):
    _, (V, F) = cgal_mesh("elephant.off")
    solver = vtp_geodesic.Solver(V, F)
    fields = [0, [17, (100, (0.2, 0.3, 0.5))], 2000, (31, (0.25, 0.75, 0.0)), np.int64(5)]
    before = solver.distances(9)
    m = solver.distance_matrix(fields, threads=threads)
    assert m.shape == (len(fields), len(V)) and m.dtype == np.float64
    for k, f in enumerate(fields):
        assert np.array_equal(m[k], vtp_geodesic.distances(V, F, f)), k
    assert np.array_equal(solver.distances(9), before)   # the solver's own field is left alone
    radius = 0.2 * diagonal(V)
    bounded = solver.distance_matrix(fields[:2], max_distance=radius, threads=threads)
    for k in range(2):
        assert np.array_equal(bounded[k], vtp_geodesic.distances(V, F, fields[k], max_distance=radius))
    assert np.isinf(bounded).any()


def test_distance_matrix_refuses_bad_fields_and_threads():
    solver = vtp_geodesic.Solver(V4, F4)
    for call, message in [
            (lambda: solver.distance_matrix(3), r"distance_matrix: fields must be a list of sources, not 3"),
            (lambda: solver.distance_matrix([0, []]), r"sources is empty"),
            (lambda: solver.distance_matrix([0, 9]), r"source 9 is not a vertex index"),
            (lambda: solver.distance_matrix([0], threads=-1), r"threads must be an integer from 0 \(every core\) to 1024, not -1"),
            (lambda: solver.distance_matrix([0], threads=1.5), r"threads must be an integer"),
            (lambda: solver.distance_matrix([0], threads=True), r"threads must be an integer"),
            (lambda: solver.distance_matrix([0], max_distance=-1), r"max_distance must be None or a non-negative number")]:
        with pytest.raises(ValueError, match=message):
            call()
    assert solver.distance_matrix([]).shape == (0, 4)
    m = solver.distance_matrix([1, 2], threads=2)
    assert m[0, 1] == 0 and m[1, 1] == pytest.approx(math.sqrt(2))
    assert np.array_equal(m[1], vtp_geodesic.distances(V4, F4, 2))


def test_unreachable_vertices_are_at_infinity():
    V, F = tetrahedron()
    V2 = np.vstack([V, V + 10, [[50, 50, 50]]])   # a second tetrahedron and an isolated vertex
    F2 = np.vstack([F, F + 4])
    solver = vtp_geodesic.Solver(V2, F2)
    d = solver.distances(0)
    assert np.isfinite(d[:4]).all() and np.isinf(d[4:]).all() and (d[4:] > 0).all()
    assert list(solver.nearest_source()[4:]) == [-1] * 5
    assert solver.path(5).shape == (0, 3)
    assert math.isinf(solver.distance_at(5, (0.2, 0.3, 0.5)))
    assert solver.distances(8)[8] == 0   # an isolated source reaches only itself


def test_approximate_distances_are_bounded_below_the_exact_ones():
    _, (V, F) = cgal_mesh("elephant.off")
    exact = vtp_geodesic.distances(V, F, 0)
    for eps in (1e-2, 1e-3):
        d = vtp_geodesic.distances(V, F, 0, approximate=eps)
        assert (d <= exact * (1 + 1e-12)).all()
        assert (exact - d <= eps * d + 1e-12).all()
        solver = vtp_geodesic.Solver(V, F)
        assert np.array_equal(solver.distances(0, approximate=eps), d)
        bound = solver.error_bound()
        assert (exact - d <= bound + 1e-12).all() and (bound <= eps * d + 1e-12).all()
        assert solver.stats()["merged_windows"] > 0
    assert np.array_equal(vtp_geodesic.distances(V, F, 0, approximate=0), exact)
    with pytest.raises(ValueError, match=r"approximate must be a finite non-negative number \(0: exact\), not -1"):
        vtp_geodesic.distances(V, F, 0, approximate=-1)
    with pytest.raises(ValueError, match=r"approximate must be a finite non-negative number"):
        vtp_geodesic.Solver(V, F).distances(0, approximate=float("nan"))


def test_flipped_faces_and_pinch_vertices_are_answered():
    # Face 0 flipped: the faces are oriented, the distances are the tetrahedron's.
    flipped = F4.copy()
    flipped[0] = flipped[0][[0, 2, 1]]
    assert np.array_equal(vtp_geodesic.distances(V4, flipped, 1), vtp_geodesic.distances(V4, F4, 1))
    solver = vtp_geodesic.Solver(V4, flipped)
    solver.distances((0, (0.2, 0.3, 0.5)))   # barycentric coordinates on the row's own vertex order
    assert solver.distance_at(0, (0.2, 0.3, 0.5)) == 0
    # Two tetrahedra sharing vertex 0 (a pinch): geodesics pass through it.
    V = np.vstack([V4, -V4[1:]])
    F = np.vstack([F4, np.where(F4 == 0, 0, F4 + 3)])
    d = vtp_geodesic.distances(V, F, 1)
    assert d[4] == pytest.approx(d[0] + 1, rel=1e-15)
    assert d[6] == pytest.approx(d[0] + 1, rel=1e-15)
    assert path_passes_through(V, F, 1, 4, V4[0])


def path_passes_through(V, F, source, target, point):
    solver = vtp_geodesic.Solver(V, F)
    solver.distances(source)
    return any(np.allclose(p, point, atol=1e-15) for p in solver.path(target))


# ---------------------------------------------------------------------------
# Bad input raises ValueError with a precise message, and nothing crashes

V4, F4 = tetrahedron()
# A Möbius strip: five triangles round a twisted band.
MOEBIUS_V = np.array([[math.cos(i * 1.2566), math.sin(i * 1.2566), 0.1 * i] for i in range(5)])
MOEBIUS_F = np.array([[0, 1, 2], [1, 2, 3], [2, 3, 4], [3, 4, 0], [4, 0, 1]])

BAD_INPUTS = [
    (lambda: vtp_geodesic.distances(V4[:, :2], F4, 0), r"V must be an array of shape \(n, 3\), not \(4, 2\)"),
    (lambda: vtp_geodesic.distances(V4.ravel(), F4, 0), r"V must be an array of shape \(n, 3\), not \(12,\)"),
    (lambda: vtp_geodesic.distances(V4.astype(complex), F4, 0), r"V must hold numbers that convert to float64 without loss, not dtype complex128"),
    (lambda: vtp_geodesic.distances(V4.astype(np.longdouble), F4, 0), r"without loss, not dtype float128"),
    (lambda: vtp_geodesic.distances([["a", "b", "c"]] * 4, F4, 0), r"V must hold numbers"),
    (lambda: vtp_geodesic.distances(np.where(np.eye(4, 3) > 0, np.nan, V4), F4, 0), r"V has a coordinate that is not a finite number \(row 0\)"),
    (lambda: vtp_geodesic.distances(np.vstack([V4[:3], [[0, 0, np.inf]]]), F4, 0), r"not a finite number \(row 3\)"),
    (lambda: vtp_geodesic.distances(V4, F4.astype(float), 0), r"F must hold integer vertex indices, not dtype float64"),
    (lambda: vtp_geodesic.distances(V4, F4[:, :2], 0), r"F must be an array of shape \(m, 3\), not \(4, 2\)"),
    (lambda: vtp_geodesic.distances(V4, np.vstack([F4, [[0, 1, 4]]]), 0), r"F has a face with a vertex index out of range \(face 4: 4, V has 4 rows\)"),
    (lambda: vtp_geodesic.distances(V4, np.vstack([F4, [[0, -1, 2]]]), 0), r"F has a negative vertex index \(face 4\)"),
    (lambda: vtp_geodesic.distances(V4, F4.astype(np.uint64) + np.uint64(2**63), 0), r"out of range"),
    (lambda: vtp_geodesic.distances(V4, np.vstack([F4, [[0, 2, 1]]]), 0), r"the edge between vertices 0 and 1 is shared by 3 faces \(at most 2 can share an edge\)"),
    (lambda: vtp_geodesic.distances(V4, [[0, 0, 1]], 0), r"face 0 has the vertex 0 twice \(a degenerate face\)"),
    (lambda: vtp_geodesic.distances(MOEBIUS_V, MOEBIUS_F, 0), r"the mesh is not orientable \(like a Möbius strip\)"),
    (lambda: vtp_geodesic.distances(V4, F4, 4), r"source 4 is not a vertex index \(the mesh has 4 vertices\)"),
    (lambda: vtp_geodesic.distances(V4, F4, -1), r"source -1 is not a vertex index \(the mesh has 4 vertices\)"),
    (lambda: vtp_geodesic.distances(V4, F4, 2**80), r"source 1208925819614629174706176 is not a vertex index \(the mesh has 4 vertices\)"),
    (lambda: vtp_geodesic.distances(V4, F4, [0, 9]), r"source 9 is not a vertex index"),
    (lambda: vtp_geodesic.distances(V4, F4, []), r"sources is empty: give at least one source"),
    (lambda: vtp_geodesic.distances(V4, F4, 1.5), r"sources must be a vertex index, a \(face, \(b0, b1, b2\)\) tuple or a list of them, not 1.5"),
    (lambda: vtp_geodesic.distances(V4, F4, True), r"sources must be a vertex index"),
    (lambda: vtp_geodesic.distances(V4, F4, "0"), r"sources must be a vertex index"),
    (lambda: vtp_geodesic.distances(V4, F4, [0, "a"]), r"source must be a vertex index or a \(face, \(b0, b1, b2\)\) tuple, not 'a'"),
    (lambda: vtp_geodesic.distances(V4, F4, (4, (0.2, 0.3, 0.5))), r"source \(4, \(0.2, 0.3, 0.5\)\): face 4 is not a face index \(the mesh has 4 faces\)"),
    (lambda: vtp_geodesic.distances(V4, F4, (0, (-0.2, 0.7, 0.5))), r"source \(0, \(-0.2, 0.7, 0.5\)\): barycentric coordinates must not be negative"),
    (lambda: vtp_geodesic.distances(V4, F4, (0, (0.2, 0.3, 0.4))), r"barycentric coordinates must sum to 1"),
    (lambda: vtp_geodesic.distances(V4, F4, (0, (1 + 1.5e-9, -0.9e-9, -0.6e-9))), r"barycentric coordinates must not exceed 1"),
    (lambda: vtp_geodesic.distances(V4, F4, (0, (float("nan"), 0.5, 0.5))), r"barycentric coordinates must be finite numbers"),
    (lambda: vtp_geodesic.distances(V4, F4, (0, ("a", 0.5, 0.5))), r"barycentric coordinates must be numbers"),
    (lambda: vtp_geodesic.distances(V4, F4, 0, max_distance=-1), r"max_distance must be None or a non-negative number, not -1"),
    (lambda: vtp_geodesic.distances(V4, F4, 0, max_distance=float("nan")), r"max_distance must be None or a non-negative number, not nan"),
    (lambda: vtp_geodesic.distances(V4, F4, 0, max_distance="far"), r"max_distance must be None or a non-negative number"),
]


@pytest.mark.parametrize("call, message", BAD_INPUTS, ids=[m for _, m in BAD_INPUTS])
def test_bad_input_raises_value_error(call, message):
    with pytest.raises(ValueError, match=message):
        call()


def test_shortest_path_between_two_points_is_the_full_fields_distance():
    _, (V, F) = cgal_mesh("elephant.off")
    solver = vtp_geodesic.Solver(V, F)
    d = solver.distances(0)
    for q in (100, 2000, (40, (0.2, 0.3, 0.5))):
        distance, path = solver.shortest_path_between(0, q)
        expected = d[q] if isinstance(q, int) else solver.distance_at(*q)
        assert distance == pytest.approx(expected, rel=1e-12)
        assert np.allclose(path[0], V[0], rtol=0, atol=0)
        assert float(np.linalg.norm(np.diff(path, axis=0), axis=1).sum()) == pytest.approx(distance, rel=1e-12)
    assert np.array_equal(solver.distances(0), d)   # the solver's field is left alone
    distance, path = solver.shortest_path_between((40, (0.2, 0.3, 0.5)), (40, (0.2, 0.3, 0.5)))
    assert distance == 0 and path.shape == (1, 3)
    with pytest.raises(ValueError):
        solver.shortest_path_between(0, len(V))


def test_bad_queries_raise_value_error_and_leave_the_solver_usable():
    solver = vtp_geodesic.Solver(V4, F4)
    with pytest.raises(RuntimeError, match=r"Solver.path: call Solver.distances\(sources\) first"):
        solver.path(0)
    with pytest.raises(RuntimeError, match=r"Solver.nearest_source: call"):
        solver.nearest_source()
    d = solver.distances(0)
    with pytest.raises(ValueError, match=r"source 7 is not a vertex index"):
        solver.distances([1, 7])
    assert list(solver.nearest_source()) == [0, 0, 0, 0], "a refused call changes nothing"
    assert solver.path(3).shape == (2, 3)
    assert np.array_equal(solver.distances(0), d)
    with pytest.raises(ValueError, match=r"target 4 is not a vertex index \(the mesh has 4 vertices\)"):
        solver.path(4)
    with pytest.raises(ValueError, match=r"target \(0, \(1, 1, 1\)\): barycentric coordinates must sum to 1"):
        solver.path((0, (1, 1, 1)))
    with pytest.raises(ValueError, match=r"distance_at \(9, \(0.2, 0.3, 0.5\)\): face 9 is not a face index"):
        solver.distance_at(9, (0.2, 0.3, 0.5))
    with pytest.raises(ValueError, match=r"distance_at takes a face index and three barycentric coordinates"):
        solver.distance_at(0, (0.5, 0.5))
    with pytest.raises(ValueError, match=r"isolines: levels must be numbers, not 'x'"):
        solver.isolines([0.5, "x"])


# ---------------------------------------------------------------------------
# The propagation releases the GIL

def test_a_second_thread_runs_during_a_long_propagation():
    _, (V, F) = cgal_mesh("bunny00.off")
    solver = vtp_geodesic.Solver(V, F)
    ticks = []
    stop = threading.Event()

    def count():
        while not stop.is_set():
            ticks.append(time.perf_counter())

    counter = threading.Thread(target=count)
    counter.start()
    try:
        start = time.perf_counter()
        solver.distances(0)
        end = time.perf_counter()
    finally:
        stop.set()
        counter.join()
    propagation = solver.stats()["propagation_time_s"]
    assert propagation > 0.05, "the propagation is too short to tell (%g s)" % propagation
    # Holding the GIL, the call would let the counter run only at its two
    # ends (one switch interval each, 5 ms); without it, all along.
    middle = [t for t in ticks if start + 0.25 * (end - start) < t < start + 0.75 * (end - start)]
    assert len(middle) > 1000, "%d counter iterations in the middle half of a %.3f s call" % (len(middle), end - start)


# ---------------------------------------------------------------------------
# The README's example runs and prints what the README says

def test_the_readme_python_example_prints_what_the_readme_shows():
    with open(README) as f:
        text = f.read()
    section = text.split("\n## Python\n", 1)[1]
    blocks = re.findall(r"```(\w*)\n(.*?)```", section, re.S)
    code = next(body for lang, body in blocks if lang == "python")
    expected = next(body for lang, body in blocks if lang == "text")
    assert len(code.strip().splitlines()) == 5
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        exec(compile(code, "README.md", "exec"), {})
    assert out.getvalue() == expected
