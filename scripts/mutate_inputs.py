#!/usr/bin/python3
"""Mutation campaign through the command line, as an attacker or a careless user would try: seeds in every format
(a cube as STL, OBJ, OFF, PLY, .msh 2.2/4.1 and .vtu, ASCII and binary, written with meshio) are truncated,
byte-flipped, given edited numbers (NaN, inf, -1, 0, 2^31-1, 1e308, a long run of digits), lines deleted or
repeated, garbage inserted; each result goes through `hexdom check` (surfaces) or `hexdom stats` (volume meshes).

A run fails when hexdom dies by a signal, hangs (10 s), exits with a code docs/cli.md does not give for a bad file
(1 is a bug), prints more or less than one line on a refusal, or exits 0 with a non-finite volume (for `check`, one
not positive). Usage: scripts/mutate_inputs.py HEXDOM [COUNT] [SEED]; prints a line per failure and a summary.
"""
import os
import random
import re
import subprocess
import sys
import tempfile

import meshio
import numpy as np


def seeds(folder):
    """The unit cube in every format hexdom reads, each file's path and the command that reads it."""
    points = []
    for i in range(3):
        for j in range(3):
            for k in range(3):
                points.append((i / 2, j / 2, k / 2))
    points = np.array(points, dtype=float)
    index = {tuple(p): n for n, p in enumerate(points)}
    tris = []
    for axis in range(3):
        for side in (0.0, 1.0):
            for a in range(2):
                for b in range(2):
                    def at(u, v):
                        p = [0.0, 0.0, 0.0]
                        p[axis] = side
                        p[(axis + 1) % 3] = u / 2
                        p[(axis + 2) % 3] = v / 2
                        return index[tuple(p)]
                    q = [at(a, b), at(a + 1, b), at(a + 1, b + 1), at(a, b + 1)]
                    if (side == 0.0):
                        q.reverse()
                    tris += [[q[0], q[1], q[2]], [q[0], q[2], q[3]]]
    surface = meshio.Mesh(points, [("triangle", np.array(tris))])
    tets = []
    for i in range(2):
        for j in range(2):
            for k in range(2):
                c = [index[(x / 2, y / 2, z / 2)] for x in (i, i + 1) for y in (j, j + 1) for z in (k, k + 1)]
                # the cube [000..111] split in six tets along its diagonal 0-7
                for a, b in ((1, 3), (3, 2), (2, 6), (6, 4), (4, 5), (5, 1)):
                    tets.append([c[0], c[a], c[b], c[7]])
    volume = meshio.Mesh(points, [("tetra", np.array(tets))])
    out = []
    for name, mesh, kw, command in [
        ("s.stl", surface, {"binary": False}, "check"),
        ("b.stl", surface, {"binary": True}, "check"),
        ("s.obj", surface, {}, "check"),
        ("s.off", surface, {}, "check"),
        ("s.ply", surface, {"binary": False}, "check"),
        ("b.ply", surface, {"binary": True}, "check"),
        ("s22.msh", surface, {"file_format": "gmsh22", "binary": False}, "check"),
        ("v41.msh", volume, {"file_format": "gmsh", "binary": False}, "stats"),
        ("b41.msh", volume, {"file_format": "gmsh", "binary": True}, "stats"),
        ("v22.msh", volume, {"file_format": "gmsh22", "binary": True}, "stats"),
        ("a.vtu", volume, {"binary": False}, "stats"),
        ("b.vtu", volume, {"binary": True, "compression": None}, "stats"),
        ("z.vtu", volume, {"binary": True, "compression": "zlib"}, "stats"),
    ]:
        path = os.path.join(folder, name)
        try:
            meshio.write(path, mesh, **kw)
        except Exception:
            continue
        out.append((path, command))
    return out


NUMBERS = [b"nan", b"inf", b"-inf", b"-1", b"0", b"2147483647", b"4294967296", b"1e308", b"-1e308", b"1e-320",
           b"9" * 400, b"-2147483648", b"3.5"]


def mutate(data, rng):
    kind = rng.randrange(7)
    if kind == 0 and data:  # truncate
        return data[: rng.randrange(len(data))]
    if kind == 1 and data:  # flip bytes
        b = bytearray(data)
        for _ in range(rng.randint(1, 4)):
            b[rng.randrange(len(b))] ^= 1 << rng.randrange(8)
        return bytes(b)
    if kind == 2:  # a number edited
        spans = [m.span() for m in re.finditer(rb"-?\d+(\.\d+)?(e-?\d+)?", data)]
        if spans:
            s, e = rng.choice(spans)
            return data[:s] + rng.choice(NUMBERS) + data[e:]
    lines = data.split(b"\n")
    if kind == 3 and len(lines) > 1:  # a line deleted
        del lines[rng.randrange(len(lines))]
        return b"\n".join(lines)
    if kind == 4 and len(lines) > 1:  # a line repeated
        k = rng.randrange(len(lines))
        lines.insert(k, lines[k])
        return b"\n".join(lines)
    if kind == 5 and data:  # garbage inserted
        k = rng.randrange(len(data))
        return data[:k] + bytes(rng.randrange(256) for _ in range(rng.randint(1, 64))) + data[k:]
    if data:  # a binary word overwritten with a huge or negative count
        b = bytearray(data)
        k = rng.randrange(max(1, len(b) - 8))
        b[k:k + 4] = rng.choice([b"\xff\xff\xff\x7f", b"\x00\x00\x00\x80", b"\xff\xff\xff\xff", b"\x00\x00\x00\x00"])
        return bytes(b)
    return data


def judge(hexdom, path, command):
    try:
        r = subprocess.run([hexdom, command, path], capture_output=True, timeout=10)
    except subprocess.TimeoutExpired:
        return "hang"
    err = r.stderr.decode("utf-8", "replace")
    if r.returncode < 0:
        return f"signal {-r.returncode}"
    if r.returncode == 0:
        m = re.search(r"volume ([^\s,]+)", r.stdout.decode("utf-8", "replace"))
        if not m:
            return None
        try:
            v = float(m.group(1))
        except ValueError:
            return f"exit 0 with volume {m.group(1)}"
        # check says a solid is valid only with a volume; stats measures any mesh and says when it is invalid
        if not np.isfinite(v) or (command == "check" and not v > 0):
            return f"exit 0 with volume {v}"
        return None
    if r.returncode not in (3, 4):
        return f"exit {r.returncode}: {err.strip()[:160]}"
    if err.count("\n") != 1 or not err.startswith("hexdom: " + path + ": "):
        return f"exit {r.returncode} in {err.count(chr(10))} lines: {err.strip()[:160]}"
    return None


def main():
    hexdom = sys.argv[1]
    count = int(sys.argv[2]) if len(sys.argv) > 2 else 2000
    rng = random.Random(int(sys.argv[3]) if len(sys.argv) > 3 else 1)
    folder = tempfile.mkdtemp(prefix="hexdom_mutate_")
    originals = [(p, c, open(p, "rb").read()) for p, c in seeds(folder)]
    outcomes = {}
    failures = 0
    for n in range(count):
        path, command, data = originals[n % len(originals)]
        mutated = mutate(data, rng)
        target = os.path.join(folder, "m_" + os.path.basename(path))
        with open(target, "wb") as f:
            f.write(mutated)
        why = judge(hexdom, target, command)
        key = os.path.splitext(path)[1]
        outcomes.setdefault(key, [0, 0])[0] += 1
        if why:
            failures += 1
            outcomes[key][1] += 1
            keep = os.path.join(folder, f"fail_{n}_" + os.path.basename(path))
            os.rename(target, keep)
            print(f"FAIL {keep} ({command}): {why}")
    for key, (runs, bad) in sorted(outcomes.items()):
        print(f"{key}: {runs} mutated inputs, {bad} failures")
    print(f"{count} mutated inputs from {len(originals)} seeds, {failures} failures")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
