#!/usr/bin/env python3
"""Orders whose transfers are feasible (spec/motion.md "Orders"): a roof laid on two pillars
over the place of a block. Precedence allows both orders (the block's sweep ends below the
roof), but with the roof laid first the block cannot be held over its place any more. The test
checks that `tcc plan --sequences count` counts 1 order (2 with --no-transfers), that
`tcc plan --sequence` takes the block first and says why, and that the compiled program (the
tasks written roof first, no workflow) runs in simulation with both parts where they belong."""

import argparse
import json
import os
import subprocess
import sys
import tempfile

FAILURES = []


def expect(name, cond, detail=""):
    print(("ok   " if cond else "FAIL ") + name)
    if not cond:
        FAILURES.append(name)
        if detail:
            print("     " + str(detail)[:3000])


def box_stl(path, lo, hi):
    """An ASCII STL of a closed box (mm)."""
    v = [(hi[0] if i & 1 else lo[0], hi[1] if i & 2 else lo[1], hi[2] if i & 4 else lo[2]) for i in range(8)]
    tris = [(0, 2, 1), (1, 2, 3), (4, 5, 6), (5, 7, 6), (0, 1, 4), (1, 5, 4),
            (2, 6, 3), (3, 6, 7), (0, 4, 2), (2, 4, 6), (1, 3, 5), (3, 7, 5)]
    with open(path, "w") as f:
        f.write("solid box\n")
        for t in tris:
            f.write("facet normal 0 0 0\n outer loop\n" +
                    "".join(f"  vertex {v[i][0]} {v[i][1]} {v[i][2]}\n" for i in t) + " endloop\nendfacet\n")
        f.write("endsolid box\n")


WORKFLOW = """\
tcc: 1
name: roof_over_block
parts:
  plate:
    mesh: meshes/plate.stl
    fixed: true
    features:
      spot: {axis: [0, 0, 1], position: [0, 0, 10 mm]}
  left_pillar:
    mesh: meshes/pillar.stl
    fixed: true
    pose: {position: [-90 mm, 0, 10 mm]}
    features:
      top: {axis: [0, 0, 1], position: [0, 0, 190 mm]}
  right_pillar: {mesh: meshes/pillar.stl, fixed: true, pose: {position: [90 mm, 0, 10 mm]}}
  roof:
    mesh: meshes/roof.stl
    pose: {position: [0, 0, 200 mm]}
    start: {position: [0, 250 mm, 0]}
    features:
      bottom: {axis: [0, 0, -1], position: [0, 0, 0]}
  block:
    mesh: meshes/block.stl
    pose: {position: [0, 0, 10 mm]}
    start: {position: [0, -250 mm, 0]}
    features:
      bottom: {axis: [0, 0, -1], position: [0, 0, 0]}
tasks:
  lay_roof: {type: place, part: roof.bottom, onto: left_pillar.top}
  set_block: {type: place, part: block.bottom, onto: plate.spot}
cell:
  controller: sim
  tools:
    gripper: {kind: gripper}
"""


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--tcc", required=True)
    ap.add_argument("--tcc-run", required=True)
    a = ap.parse_args()
    tcc, tcc_run = os.path.abspath(a.tcc), os.path.abspath(a.tcc_run)
    with tempfile.TemporaryDirectory() as d:
        os.makedirs(os.path.join(d, "meshes"))
        box_stl(os.path.join(d, "meshes", "plate.stl"), (-150, -100, 0), (150, 100, 10))
        box_stl(os.path.join(d, "meshes", "pillar.stl"), (-10, -40, 0), (10, 40, 190))
        box_stl(os.path.join(d, "meshes", "roof.stl"), (-100, -40, 0), (100, 40, 10))
        box_stl(os.path.join(d, "meshes", "block.stl"), (-15, -15, 0), (15, 15, 30))
        with open(os.path.join(d, "workflow.yaml"), "w") as f:
            f.write(WORKFLOW)

        def run(tool, *args):
            return subprocess.run([tool] + list(args), capture_output=True, text=True, cwd=d, timeout=300)

        count = run(tcc, "plan", "-q", "--sequences", "count", "--format", "json", "workflow.yaml")
        straight = run(tcc, "plan", "-q", "--sequences", "count", "--no-transfers", "--format", "json",
                       "workflow.yaml")
        n = json.loads(count.stdout).get("sequences") if count.returncode == 0 else None
        m = json.loads(straight.stdout).get("sequences") if straight.returncode == 0 else None
        expect("the precedence graph allows 2 orders, their transfers 1", (m, n) == ("2", "1") or (m, n) == (2, 1),
               (m, n, count.stderr, straight.stderr))
        seq = run(tcc, "plan", "--color=never", "--sequence", "workflow.yaml")
        lines = [l.strip() for l in seq.stdout.splitlines()]
        expect("tcc plan --sequence sets the block before laying the roof, and says why",
               seq.returncode == 0 and lines[1:3] == ["1. set_block", "2. lay_roof"] and
               "a transfer of task 'set_block' is impossible" in seq.stderr and
               "tcc takes the order set_block, lay_roof" in seq.stderr, (seq.stdout, seq.stderr))
        k = run(tcc, "compile", "--color=never", "-o", "out", "workflow.yaml")
        expect("tcc compile exits 0", k.returncode == 0, k.stderr)
        order = []
        if k.returncode == 0:
            with open(os.path.join(d, "out", "bundle.json")) as f:
                order = [t["name"] for t in json.load(f)["tasks"]]
        expect("the bundle runs the block first", order == ["set_block", "lay_roof"], order)
        trace = os.path.join(d, "trace.jsonl")
        r = run(tcc_run, "--sim", "--auto", "-q", "--trace", trace, "out")
        end = []
        if os.path.exists(trace):
            with open(trace) as f:
                end = [e for e in (json.loads(l) for l in f if l.strip()) if e.get("ev") == "end"]
        errors = end[-1].get("assembly_error", {}) if end else {}
        expect("tcc-run --sim ends in success with the block and the roof where they belong (1 mm)",
               r.returncode == 0 and end and end[-1].get("outcome") == "success" and
               errors and max(errors.values()) <= 1e-3, (r.stdout[-1500:], errors))
    print(f"{len(FAILURES)} failure(s)")
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
