"""hexdom: hex-dominant volume meshes from closed surfaces and CAD models.

Every function takes the command line's options as keyword arguments, by the same names (``--min-quality`` is
``min_quality=``) and with the same defaults and checks: the options are parsed by the command line's own
definitions. A flag is ``True``; a repeatable option (``group``) takes a list, and ``group`` a dict too.

    >>> import hexdom
    >>> m = hexdom.mesh("part.stl", size=0.1)            # or hexdom.mesh((points, triangles), ...)
    >>> m.stats["hex_ratio"]["volume"]
    >>> m.write("part.msh")                               # as `hexdom mesh part.stl -o part.msh --size 0.1`
    >>> m.to_meshio()

Failures raise a subclass of :class:`hexdom.Error` whose ``code`` is the command line's exit code. The GIL is
released while a run goes on; ``progress(message, fraction)`` is called as it does (fraction -1 when a stage
begins), and an exception it raises, or Ctrl-C, stops the run. ``threads`` bounds the worker threads (0: all cores).
"""

import math

from . import _hexdom

__version__ = _hexdom.version
built_with = _hexdom.built_with

__all__ = ["mesh", "check", "stats", "surface", "field", "recombine", "Mesh", "Error", "UsageError",
           "UnreadableInputError", "InvalidGeometryError", "MeshingFailedError", "OutputError",
           "NotBuiltError", "InternalError"]


class Error(Exception):
    """A failure hexdom reports: ``code`` is the command line's exit code (docs/cli.md), ``category`` its name."""
    code = 1
    category = "internal"

    def __init__(self, message):
        super().__init__(message)
        self.message = message


class InternalError(Error):
    code, category = 1, "internal"


class UsageError(Error):
    """An unknown option, or a value out of its range (exit code 2)."""
    code, category = 2, "usage"


class UnreadableInputError(Error):
    """A missing file, an unknown format, malformed content or arrays (exit code 3)."""
    code, category = 3, "unreadable input"


class InvalidGeometryError(Error):
    """Read, but not a valid closed solid, or not a valid mesh for the command (exit code 4)."""
    code, category = 4, "invalid geometry"


class MeshingFailedError(Error):
    """A meshing stage could not finish (exit code 5)."""
    code, category = 5, "meshing failed"


class OutputError(Error):
    """An output could not be written (exit code 6)."""
    code, category = 6, "output"


class NotBuiltError(Error):
    """Something hexdom recognises but does not do yet (exit code 64)."""
    code, category = 64, "not implemented"


_BY_CODE = {c.code: c for c in (InternalError, UsageError, UnreadableInputError, InvalidGeometryError,
                                MeshingFailedError, OutputError, NotBuiltError)}


def _call(function, *args):
    try:
        return function(*args)
    except _hexdom.Failure as failure:
        code, message = failure.args
        raise _BY_CODE.get(code, InternalError)(message) from None


def _arguments(options):
    """Keyword arguments as command-line tokens: key_name=value -> --key-name value."""
    tokens = []
    for key, value in options.items():
        name = "--" + key.replace("_", "-")
        if value is None or value is False:
            continue
        if value is True:
            tokens.append(name)
            continue
        if key == "group" and isinstance(value, dict):
            value = ["%s=%s" % (n, ",".join(str(i) for i in ids)) for n, ids in value.items()]
        values = value if isinstance(value, (list, tuple)) else [value]
        for v in values:
            tokens += [name, repr(float(v)) if isinstance(v, float) else str(v)]
    return tokens


def _source(source):
    """A path, or (points, triangles) arrays: the (path, points, triangles) the compiled half takes."""
    if isinstance(source, (str, bytes)) or hasattr(source, "__fspath__"):
        import os
        return os.fsdecode(source), None, None
    try:
        points, triangles = source
    except (TypeError, ValueError):
        raise UsageError("expected a path or a (points, triangles) pair of arrays") from None
    return "", points, triangles


class Mesh:
    """A hex-dominant mesh: ``points`` (n, 3); ``cells`` a list of (type, nodes) blocks in meshio's types and node
    order (tetra, pyramid, wedge, hexahedron), with ``quality`` (scaled Jacobian) and ``region`` per block; the
    boundary faces ``boundary`` (triangle, quad blocks) with ``boundary_groups``; ``group_names`` {id: name};
    ``stats`` and ``report`` as the command line's JSON report has them."""

    def __init__(self, run):
        self._run = run
        data = run.data
        self.points = data["points"]
        self.cells = data["cells"]
        self.quality = data["quality"]
        self.region = data["region"]
        self.boundary = data["boundary"]
        self.boundary_groups = data["boundary_groups"]
        self.group_names = data["group_names"]
        self.region_names = data["region_names"]
        self.report = run.report
        self.stats = self.report["stats"]

    def cells_of(self, cell_type):
        """The (m, k) node array of one type ("hexahedron", ...), empty when the mesh has none."""
        import numpy
        for name, nodes in self.cells:
            if name == cell_type:
                return nodes
        return numpy.zeros((0, {"tetra": 4, "pyramid": 5, "wedge": 6, "hexahedron": 8}[cell_type]), dtype=int)

    def write(self, path, binary=False, msh_version="4.1"):
        """Writes the mesh as the command line does (.vtu, .msh or Abaqus .inp), byte for byte."""
        _call(self._run.write, str(path), _arguments({"binary": binary, "msh_version": msh_version}))

    def to_meshio(self):
        """A meshio.Mesh with the blocks, cell data and group names meshio reads from hexdom's .vtu."""
        import meshio
        import numpy
        cells = list(self.cells) + list(self.boundary)
        faces = [len(g) for g in self.boundary_groups]
        cell_data = {
            "cell_type": [numpy.full(len(n), {"tetra": 4, "pyramid": 7, "wedge": 6, "hexahedron": 5}[t],
                                     dtype=numpy.int32) for t, n in self.cells]
            + [numpy.full(n, 2 if t == "triangle" else 3, dtype=numpy.int32)
               for (t, _), n in zip(self.boundary, faces)],
            "quality": list(self.quality) + [numpy.full(n, math.nan) for n in faces],
            "region": [numpy.asarray(r, dtype=numpy.int32) for r in self.region]
            + [numpy.asarray(g, dtype=numpy.int32) for g in self.boundary_groups],
            "boundary_id": [numpy.full(len(n), -1, dtype=numpy.int32) for _, n in self.cells]
            + [numpy.asarray(g, dtype=numpy.int32) for g in self.boundary_groups],
        }
        field_data = {}
        for i, name in sorted(self.group_names.items()):
            field_data[name] = numpy.array([i, 2], dtype=numpy.int32)
        for i, name in sorted(self.region_names.items()):
            field_data[name + "_3" if name in field_data else name] = numpy.array([i, 3], dtype=numpy.int32)
        point_data = {}
        if len(self._run.point_order):
            point_data = {"order": self._run.point_order, "smoothness": self._run.point_smoothness}
        return meshio.Mesh(self.points, cells, point_data=point_data, cell_data=cell_data, field_data=field_data)

    def __repr__(self):
        s = self.stats
        return "<hexdom.Mesh: %d vertices, %d cells, %.1f %% hexahedra by volume>" % (
            s["vertices"], s["cells"], 100 * s["hex_ratio"]["volume"])


def mesh(source, *, progress=None, threads=0, **options):
    """Meshes a closed surface or CAD model: a path, or (points, triangles) arrays. ``options`` are
    ``hexdom mesh``'s (size=0.1 or size="2%", surface="keep", output="part.msh", report="part.json", ...)."""
    path, points, triangles = _source(source)
    return Mesh(_call(_hexdom.mesh, path, points, triangles, _arguments(options), progress, threads))


def check(source, **options):
    """Reads and validates a closed surface: the report of ``hexdom check --json`` as a dict (``report["valid"]``);
    with ``size=`` also the estimate of meshing it at that size (``report["estimate"]``)."""
    path, points, triangles = _source(source)
    return _call(_hexdom.check, path, points, triangles, _arguments(options))


def stats(mesh_or_path):
    """Hex ratio, validity, quality and conformity of a mesh file (.msh, .vtu) or of a :class:`Mesh`."""
    if isinstance(mesh_or_path, Mesh):
        return mesh_or_path.stats
    return _call(_hexdom.stats, str(mesh_or_path))


def surface(source, *, threads=0, **options):
    """The boundary resampled along the cross field (``hexdom surface``'s options): a dict with points, triangles,
    patch and the report."""
    path, points, triangles = _source(source)
    return _call(_hexdom.surface, path, points, triangles, _arguments(options), threads)


def field(source, *, progress=None, threads=0, **options):
    """The background mesh and its frame field (``hexdom field``'s options): a dict with points, tets, frames
    (n, 3, 3: the axes u, v, w as rows), smoothness, size and the report."""
    path, points, triangles = _source(source)
    return _call(_hexdom.field, path, points, triangles, _arguments(options), progress, threads)


def recombine(points, tets, *, progress=None, threads=0, **options):
    """Recombines a tet mesh (points (n, 3), tets (m, 4) positively oriented) with ``hexdom recombine``'s options:
    a :class:`Mesh`."""
    return Mesh(_call(_hexdom.recombine, points, tets, _arguments(options), progress, threads))

