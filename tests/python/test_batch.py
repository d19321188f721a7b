# `hexdom batch` and `hexdom summary`: a folder of parts with a broken one, resumed; manifests; the Snakemake
# workflow's summary against the batch's.
import csv
import json
import shutil
import subprocess

import pytest


def run(exe, *args, cwd=None):
    return subprocess.run([exe, *map(str, args)], capture_output=True, text=True, cwd=cwd)


@pytest.fixture
def parts(data, tmp_path):
    folder = tmp_path / "parts"
    folder.mkdir()
    for name in ("paper/cube_h0.1.stl", "real/anchor.off", "real/hinge.stl", "real/lever.stl"):
        shutil.copy(data / name, folder)
    shutil.copy(data / "bad" / "bad-stl-wing.stl", folder / "broken.stl")
    return folder


def summary(path):
    with open(path, newline="") as f:
        return {row["part"]: row for row in csv.DictReader(f)}


def test_five_parts_one_broken_then_resumed(exe, parts, tmp_path):
    out = tmp_path / "out"
    first = run(exe, "batch", *sorted(parts.iterdir()), "-o", out, "--jobs", "2", "--size", "8%")
    assert first.returncode == 5, first.stderr
    meshes = sorted(p.name for p in out.glob("*.vtu"))
    assert meshes == ["anchor.vtu", "cube_h0.1.vtu", "hinge.vtu", "lever.vtu"]
    assert sorted(p.name for p in out.glob("*.json") if p.name != "summary.json") == [
        "anchor.json", "cube_h0.1.json", "hinge.json", "lever.json"]
    rows = summary(out / "summary.csv")
    assert rows["broken"]["status"] == "failed" and "broken.stl" in rows["broken"]["error"]
    assert all(rows[p]["status"] == "meshed" for p in ("anchor", "cube_h0.1", "hinge", "lever"))
    assert float(rows["cube_h0.1"]["hex % volume"]) >= 95
    for name in ("anchor", "cube_h0.1", "hinge", "lever"):
        report = json.loads((out / (name + ".json")).read_text())
        assert int(rows[name]["cells"]) == report["stats"]["cells"]
        assert report["arguments"][-2:] == ["--size", "8%"]
        # The estimate before the run: the memory at least what the run took, the cells within a factor of 15 (it
        # counts a cell per input triangle, for a boundary that keeps them: the cube resampled at 8 % has 380 for
        # 2 208; and h, not the thin walls' sizes: lever's land, a cell across, has 8 436 for 813).
        estimate = report["estimate"]
        assert report["peak_memory_bytes"] <= estimate["memory_bytes"], name
        assert 0.1 <= report["stats"]["cells"] / estimate["cells"] <= 15, name
    listed = json.loads((out / "summary.json").read_text())
    assert [r["part"] for r in listed] == sorted(rows)
    refused = run(exe, "-q", "mesh", parts / "broken.stl", "-o", tmp_path / "x.vtu")
    assert listed[1]["exit_code"] == refused.returncode != 0 and listed[1]["error"] in refused.stderr
    assert "| broken | failed |" in (out / "summary.md").read_text()
    stamps = {p.name: p.stat().st_mtime_ns for p in out.glob("*.vtu")}

    again = run(exe, "batch", *sorted(parts.iterdir()), "-o", out, "--jobs", "2", "--size", "8%")
    assert again.returncode == 5
    rows = summary(out / "summary.csv")
    assert all(rows[p]["status"] == "up to date" for p in ("anchor", "cube_h0.1", "hinge", "lever"))
    assert rows["broken"]["status"] == "failed"
    assert {p.name: p.stat().st_mtime_ns for p in out.glob("*.vtu")} == stamps
    assert "4 up to date, 1 to mesh" in again.stderr

    # Other options make the parts out of date.
    (parts / "broken.stl").unlink()
    changed = run(exe, "batch", parts / "anchor.off", parts / "lever.stl", "-o", out, "--size", "9%")
    assert changed.returncode == 0, changed.stderr
    rows = summary(out / "summary.csv")
    assert set(rows) == {"anchor", "lever"} and all(r["status"] == "meshed" for r in rows.values())


def test_manifests_give_each_part_its_options(exe, data, tmp_path):
    shutil.copy(data / "paper" / "cube_h0.1.stl", tmp_path)
    shutil.copy(data / "real" / "anchor.off", tmp_path)
    (tmp_path / "parts.csv").write_text(
        'part,size,format,groups,options\n'
        'cube_h0.1.stl,0.25,msh,"top=5;sides=0,1,2,3",--seed 3\n'
        'anchor.off,7%,,,\n')
    r = run(exe, "batch", "--manifest", tmp_path / "parts.csv", "-o", tmp_path / "csv", "--size", "0.5", "--seed", "9")
    assert r.returncode == 0, r.stderr
    cube = json.loads((tmp_path / "csv" / "cube_h0.1.json").read_text())
    # The part's own options win over the batch's.
    assert cube["options"]["size"] == 0.25 and cube["options"]["seed"] == 3
    anchor = json.loads((tmp_path / "csv" / "anchor.json").read_text())
    assert anchor["arguments"][-4:] == ["--seed", "9", "--size", "7%"]
    assert [g["name"] for g in cube["options"]["groups"]] == ["top", "sides"]
    assert (tmp_path / "csv" / "cube_h0.1.msh").exists() and (tmp_path / "csv" / "anchor.vtu").exists()
    (tmp_path / "parts.json").write_text(json.dumps(
        [{"part": "cube_h0.1.stl", "size": 0.25, "format": "msh", "groups": ["top=5", "sides=0,1,2,3"],
          "options": ["--seed", "3"]},
         {"part": "anchor.off", "size": "7%"}]))
    r = run(exe, "batch", "--manifest", tmp_path / "parts.json", "-o", tmp_path / "json", "--size", "0.5", "--seed", "9")
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "json" / "cube_h0.1.msh").read_bytes() == (tmp_path / "csv" / "cube_h0.1.msh").read_bytes()
    # Bad manifests and options: one line, the documented code, before any part is meshed.
    (tmp_path / "bad.csv").write_text("part,colour\nanchor.off,red\n")
    r = run(exe, "batch", "--manifest", tmp_path / "bad.csv", "-o", tmp_path / "bad")
    assert r.returncode == 3 and "unknown column 'colour'" in r.stderr and r.stderr.count("\n") == 1
    (tmp_path / "bad.json").write_text('[{"part": "anchor.off", "options": ["--min-quality", "7"]}]')
    r = run(exe, "batch", "--manifest", tmp_path / "bad.json", "-o", tmp_path / "bad")
    assert r.returncode == 2 and "part 1" in r.stderr and not (tmp_path / "bad").exists()
    r = run(exe, "batch", tmp_path / "anchor.off", tmp_path / "anchor.off", "-o", tmp_path / "bad")
    assert r.returncode == 2 and "a second part named 'anchor'" in r.stderr


def test_the_workflow_summary_is_the_batch_summary(exe, data, tmp_path):
    names = ["paper/cube_h0.1.stl", "real/anchor.off", "real/hinge.stl"]
    config = {"hexdom": exe, "output_dir": str(tmp_path / "snake"), "options": ["--size", "8%"],
              "threads_per_part": 1, "parts": [str(data / n) for n in names]}
    (tmp_path / "config.json").write_text(json.dumps(config))
    workflow = data.parent / "workflow" / "Snakefile"
    r = subprocess.run(["snakemake", "-s", workflow, "--configfile", tmp_path / "config.json", "--cores", "2",
                        "--directory", tmp_path, "-q"], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    # The jobs' memory comes from hexdom's estimate, not the default.
    plan = subprocess.run(["snakemake", "-s", workflow, "--configfile", tmp_path / "config.json", "--cores", "2",
                           "--directory", tmp_path, "--forceall", "--dry-run", "--printshellcmds"],
                          capture_output=True, text=True)
    assert plan.returncode == 0, plan.stdout + plan.stderr
    assert "mem_mb=" in plan.stdout and "mem_mb=4000" not in plan.stdout, plan.stdout
    b = run(exe, "batch", *[data / n for n in names], "-o", tmp_path / "batch", "--size", "8%", "--jobs", "2")
    assert b.returncode == 0, b.stderr
    ours, theirs = summary(tmp_path / "batch" / "summary.csv"), summary(tmp_path / "snake" / "summary.csv")
    assert set(ours) == set(theirs) == {"cube_h0.1", "anchor", "hinge"}
    for part in ours:
        for column in ("status", "cells", "hex % number", "hex % volume", "worst quality"):
            assert ours[part][column] == theirs[part][column], (part, column)
