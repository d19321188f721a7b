# The Python module against the command line: the same mesh bit for bit, the same counts, an exception per error
# category, meshio round trips.
import collections
import json
import math
import subprocess
import sys

import meshio
import numpy
import pytest

import hexdom


def cube(n=4):
    """The unit cube as arrays: each face an n x n grid of squares split into two triangles, outward."""
    index, points, triangles = {}, [], []

    def point(p):
        key = tuple(round(c * n) for c in p)
        if key not in index:
            index[key] = len(points)
            points.append(p)
        return index[key]
    for axis in range(3):
        for side in (0.0, 1.0):
            u, v = (axis + 1) % 3, (axis + 2) % 3
            for i in range(n):
                for j in range(n):
                    corners = []
                    for a, b in ((i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)):
                        p = [0.0, 0.0, 0.0]
                        p[axis], p[u], p[v] = side, a / n, b / n
                        corners.append(point(p))
                    if side == 0.0:
                        corners.reverse()
                    a, b, c, d = corners
                    triangles += [(a, b, c), (a, c, d)]
    return numpy.array(points, dtype=float), numpy.array(triangles, dtype=numpy.int64)


# Each cell's corners in meshio's node order (VTK's, and Gmsh's for the wedge), with the three neighbours that make
# a positive frame at a valid corner; and its faces. A pyramid's apex has four edges, and is left to its base's.
CORNERS = {
    "tetra": [(0, 1, 2, 3)],
    "pyramid": [(0, 1, 3, 4), (1, 2, 0, 4), (2, 3, 1, 4), (3, 0, 2, 4)],
    "wedge": [(0, 1, 2, 3), (1, 2, 0, 4), (2, 0, 1, 5), (3, 5, 4, 0), (4, 3, 5, 1), (5, 4, 3, 2)],
    "hexahedron": [(0, 1, 3, 4), (1, 2, 0, 5), (2, 3, 1, 6), (3, 0, 2, 7), (4, 7, 5, 0), (5, 4, 6, 1), (6, 5, 7, 2),
                   (7, 6, 4, 3)],
}
FACES = {
    "tetra": [(0, 1, 2), (0, 1, 3), (1, 2, 3), (0, 2, 3)],
    "pyramid": [(0, 1, 2, 3), (0, 1, 4), (1, 2, 4), (2, 3, 4), (3, 0, 4)],
    "wedge": [(0, 1, 2), (3, 4, 5), (0, 1, 4, 3), (1, 2, 5, 4), (2, 0, 3, 5)],
    "hexahedron": [(0, 1, 2, 3), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7)],
}


def assert_solver_ready(m):
    """From the cells themselves, not from hexdom's own figures: every corner positive, no face in more than two
    cells, and no quad face on the outside that two triangles cover (a hanging quad)."""
    mesh = m.to_meshio()
    faces = collections.Counter()
    solids = [block for block in mesh.cells if block.type not in ("triangle", "quad")]  # the boundary faces aside
    assert solids
    for block in solids:
        assert block.type in CORNERS, block.type
        p = mesh.points
        for cell in block.data:
            for a, b, c, d in CORNERS[block.type]:
                o = p[cell[a]]
                assert numpy.linalg.det(numpy.array([p[cell[b]] - o, p[cell[c]] - o, p[cell[d]] - o])) > 0
            for f in FACES[block.type]:
                faces[frozenset(int(cell[k]) for k in f)] += 1
    assert max(faces.values()) <= 2
    outside = {f for f, n in faces.items() if n == 1}
    for f in outside:
        if len(f) == 4:
            a, b, c, d = sorted(f)
            halves = [({a, b, c}, {a, c, d}), ({a, b, d}, {b, c, d}), ({a, b, c}, {a, b, d}),
                      ({a, c, d}, {b, c, d})]
            assert not any(frozenset(x) in outside and frozenset(y) in outside for x, y in halves)


def cli(exe, *args):
    return subprocess.run([exe, "-q", *map(str, args)], capture_output=True, text=True)


def test_cube_from_arrays_is_the_cli_mesh_of_the_same_surface(exe, tmp_path):
    points, triangles = cube()
    off = tmp_path / "cube.off"
    off.write_text("OFF\n%d %d 0\n" % (len(points), len(triangles)) + "".join("%r %r %r\n" % tuple(p) for p in points)
                   + "".join("3 %d %d %d\n" % tuple(t) for t in triangles))
    m = hexdom.mesh((points, triangles), size=0.25)
    assert_solver_ready(m)
    assert m.stats["hex_ratio"]["volume"] >= 0.95
    assert abs(m.stats["volume"] - 1.0) < 1e-9
    m.write(tmp_path / "py.msh")
    assert cli(exe, "mesh", off, "--size", "0.25", "-o", tmp_path / "cli.msh").returncode == 0
    assert (tmp_path / "py.msh").read_bytes() == (tmp_path / "cli.msh").read_bytes()


def test_paper_case_from_a_path_matches_the_cli(exe, data, tmp_path):
    path = data / "paper" / "cube_hemisphere_h0.05.stl"
    options = {"size": 0.12, "seed": 3, "min_quality": 0.35}
    m = hexdom.mesh(path, **options)
    m.write(tmp_path / "py.vtu")
    r = cli(exe, "mesh", path, "--size", "0.12", "--seed", "3", "--min-quality", "0.35", "-o", tmp_path / "cli.vtu",
            "--report", tmp_path / "cli.json")
    assert r.returncode == 0, r.stderr
    report = json.loads((tmp_path / "cli.json").read_text())
    assert m.stats == report["stats"]
    assert m.report["input_sha256"] == report["input_sha256"]
    assert (tmp_path / "py.vtu").read_bytes() == (tmp_path / "cli.vtu").read_bytes()
    # The blocks meshio reads from the command line's .vtu are the module's own.
    theirs = meshio.read(tmp_path / "cli.vtu")
    ours = m.to_meshio()
    numpy.testing.assert_array_equal(ours.points, theirs.points)
    assert [b.type for b in ours.cells] == [b.type for b in theirs.cells]
    for a, b in zip(ours.cells, theirs.cells):
        numpy.testing.assert_array_equal(a.data, b.data)
    for name in ("quality", "region", "boundary_id", "cell_type"):
        for a, b in zip(ours.cell_data[name], theirs.cell_data[name]):
            numpy.testing.assert_array_equal(a, b)
    assert set(ours.field_data) == set(theirs.field_data)


def test_to_meshio_round_trip_keeps_the_counts_and_the_volume(tmp_path):
    m = hexdom.mesh(cube(), size=0.3)
    path = tmp_path / "round.vtu"
    meshio.write(path, m.to_meshio())
    again = hexdom.stats(path)
    assert again["cells_by_type"] == m.stats["cells_by_type"]
    assert abs(again["volume"] - m.stats["volume"]) < 1e-12
    assert again["boundary"]["triangles"] + again["boundary"]["quads"] == sum(len(g) for g in m.boundary_groups)


def test_the_same_mesh_whatever_the_threads():
    one = hexdom.mesh(cube(), size=0.2, threads=1)
    two = hexdom.mesh(cube(), size=0.2, threads=2)
    numpy.testing.assert_array_equal(one.points, two.points)
    for (ta, a), (tb, b) in zip(one.cells, two.cells):
        assert ta == tb
        numpy.testing.assert_array_equal(a, b)


def test_progress_is_reported_and_its_exception_stops_the_run():
    seen = []
    hexdom.mesh(cube(), size=0.3, progress=lambda message, fraction: seen.append((message, fraction)))
    assert any(f < 0 for _, f in seen) and any(0 <= f <= 1 for _, f in seen)

    class Stop(Exception):
        pass

    def stop(message, fraction):
        if fraction >= 0:
            raise Stop(message)
    with pytest.raises(Stop):
        hexdom.mesh(cube(), size=0.3, progress=stop)


def test_an_exception_for_each_error_category(data, tmp_path):
    with pytest.raises(hexdom.UsageError) as e:
        hexdom.mesh(cube(), sise=0.3)
    assert e.value.code == 2 and "--sise" in str(e.value)
    with pytest.raises(hexdom.UsageError):
        hexdom.mesh(cube(), min_quality=2.0)
    with pytest.raises(hexdom.UnreadableInputError) as e:
        hexdom.mesh(tmp_path / "missing.stl")
    assert e.value.code == 3 and "missing.stl" in str(e.value)
    points, triangles = cube()
    with pytest.raises(hexdom.UnreadableInputError):
        hexdom.mesh((points, triangles + 100))
    with pytest.raises(hexdom.InvalidGeometryError) as e:
        hexdom.mesh((points, triangles[:-1]))  # a hole
    assert e.value.code == 4
    with pytest.raises(hexdom.OutputError) as e:
        hexdom.mesh(cube(), size=0.5, output=tmp_path / "no" / "such" / "folder" / "x.vtu")
    assert e.value.code == 6
    assert not (tmp_path / "no").exists()
    # The categories no small input provokes, through the same translation.
    for code, cls in ((1, hexdom.InternalError), (5, hexdom.MeshingFailedError), (64, hexdom.NotBuiltError)):
        with pytest.raises(cls) as e:
            hexdom._call(hexdom._hexdom._fail, code, "message %d" % code)
        assert e.value.code == code and str(e.value) == "message %d" % code
    assert all(issubclass(c, hexdom.Error) for c in (hexdom.UsageError, hexdom.OutputError))


def test_output_and_report_are_written_as_the_cli_writes_them(data, tmp_path):
    m = hexdom.mesh(cube(), size=0.5, output=tmp_path / "c.msh", report=tmp_path / "c.json", group={"walls": [0, 1]})
    report = json.loads((tmp_path / "c.json").read_text())
    # The report matches its schema, as the command line's do (tests/validate_report.py).
    (tmp_path / "f.json").write_text(json.dumps(hexdom.field(cube(), size=0.4)["report"]))
    (tmp_path / "s.json").write_text(json.dumps(hexdom.surface(cube(), size=0.4)["report"]))
    source = data.parent
    checked = subprocess.run([sys.executable, source / "tests" / "validate_report.py", source / "docs" / "schemas",
                              tmp_path / "c.json", tmp_path / "f.json", tmp_path / "s.json"],
                             capture_output=True, text=True)
    assert checked.returncode == 0, checked.stdout
    assert report["stats"] == m.stats
    assert report["input_sha256"] is None and report["outputs"] == [str(tmp_path / "c.msh"), str(tmp_path / "c.json")]
    assert "walls" in m.group_names.values()
    assert "walls" in (tmp_path / "c.msh").read_text()


def test_check_stats_surface_field_recombine(exe, data, tmp_path):
    report = hexdom.check(cube())
    assert report["valid"] and report["triangles"] == 6 * 2 * 16 and abs(report["volume"] - 1) < 1e-12
    assert "estimate" not in report
    estimate = hexdom.check(cube(), size=0.25)["estimate"]
    assert estimate["size"] == 0.25 and abs(estimate["cubes"] - 64) < 1e-9
    assert estimate["cells"] >= estimate["cubes"] and estimate["memory_bytes"] > 0
    points, triangles = cube()
    assert not hexdom.check((points, triangles[:-1]))["valid"]
    s = hexdom.surface(cube(), size=0.25)
    assert s["triangles"].shape[1] == 3 and s["report"]["resampled"]
    assert len(s["patch"]) == len(s["triangles"])
    f = hexdom.field(cube(), size=0.3)
    assert f["frames"].shape == (len(f["points"]), 3, 3) and len(f["smoothness"]) == len(f["points"])
    axes = f["frames"][0]
    numpy.testing.assert_allclose(axes @ axes.T, numpy.eye(3), atol=1e-12)
    tets_file = data / "gmsh" / "cube_hemisphere_tets.msh"
    tets = meshio.read(tets_file)
    block = [b.data for b in tets.cells if b.type == "tetra"][0]
    r = hexdom.recombine(tets.points, block, output=tmp_path / "py.msh")
    assert_solver_ready(r)
    assert r.stats["cells_by_type"]["hexahedron"]["count"] > 0
    assert cli(exe, "recombine", tets_file, "-o", tmp_path / "cli.msh").returncode == 0
    assert hexdom.stats(tmp_path / "cli.msh")["cells_by_type"] == r.stats["cells_by_type"]
