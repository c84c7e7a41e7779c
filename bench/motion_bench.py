#!/usr/bin/env python3
"""Transfer planning (lib/motion, issue 13): planning time per transfer and path length against
the straight line, on every shipped example, on IKEA's LACK table assembled upside down (when
../shared/data is present: the project tests/scripts/real_assemblies_test.py's ikea_upside_down
builds), on a generated 20-block project and on a synthetic cluttered cell (60 fixed boxes and
pillars between the carried parts' starts and their targets). tcc_motion_bench does the
planning; this script prints the figures. Goals: median under 50 ms per transfer on the
examples; the 20-task project compiles (`tcc compile`, whole process) in under 2 s.

Baseline, measured in the same run on the same problems: OMPL's standard setup (SimpleSetup,
RRTConnect, the default DiscreteMotionValidator at its default resolution, simplifySolution)
with the same validity test and the same iteration budget. Both planners' paths are checked
again every 1 mm of travel: "near" counts paths that come within the 5 mm margin between their
checks, "touch" those that touch or cross something."""

import argparse
import contextlib
import io
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from common import repeat, table  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def planned(transfers):
    return [t for t in transfers if t.get("planned") and "seconds" in t]


def ratio(length, straight):
    return length / straight if straight > 1e-9 else 1.0


def ms(s):
    return f"{s * 1000:.1f}"


def summary_row(name, transfers):
    """One table row: tcc's figures, then the baseline's, over the planned transfers."""
    ts = planned(transfers)
    if not ts:
        return (name, "0", "-", "-", "-", "-", "-", "-", "-", "-", "-")
    found = [t for t in ts if t["status"] == "found"]
    worst = max(ts, key=lambda t: t["seconds"])
    ratios = [ratio(t["length"], t["straight_length"]) for t in found] or [math.nan]
    row = [name, str(len(ts)), f"{sum(t['straight'] for t in ts)}/{len(found)}",
           ms(statistics.median(t["seconds"] for t in ts)),
           f"{ms(worst['seconds'])} ({worst['task']})",
           f"{statistics.median(ratios):.3f} / {max(ratios):.3f}",
           f"{sum(t.get('within_margin', False) for t in ts)}/{sum(t.get('touches', False) for t in ts)}"]
    bs = [(t, t["baseline"]) for t in ts if "baseline" in t]
    if bs:
        solved = [(t, b) for t, b in bs if b["solved"]]
        bratios = [ratio(b["length"], t["straight_length"]) for t, b in solved] or [math.nan]
        row += [f"{len(solved)}/{len(bs)}", ms(statistics.median(b["seconds"] for _, b in bs)),
                ms(max(b["seconds"] for _, b in bs)),
                f"{statistics.median(bratios):.3f} / {max(bratios):.3f}",
                f"{sum(b['within_margin'] for _, b in bs)}/{sum(b['touches'] for _, b in bs)}"]
    else:
        row += ["-"] * 5
    return tuple(row)


HEADERS = ["", "transfers", "straight/found", "median ms", "worst ms (task)", "length ratio med/worst",
           "near/touch", "OMPL solved", "OMPL median ms", "OMPL worst ms", "OMPL ratio med/worst",
           "OMPL near/touch"]


def bench_project(exe, workflow, extra, cwd=ROOT):
    out = subprocess.run([exe, "project", workflow] + extra, capture_output=True, text=True, cwd=cwd)
    if out.returncode != 0:
        raise SystemExit(f"tcc_motion_bench project {workflow} exited {out.returncode}: {out.stderr[-2000:]}")
    return json.loads(out.stdout)


def ikea_upside_down(root, data):
    """Builds real_assemblies_test.py's ikea_upside_down project in root (meshes copied there)
    without running its checks: the test's commands are stubbed and the workflows it writes,
    one per order of the four legs (24), are kept as workflow_1.yaml ... workflow_24.yaml.
    Returns their paths (none without the data)."""
    sys.path.insert(0, os.path.join(ROOT, "tests", "scripts"))
    import real_assemblies_test as rat

    texts = []
    real_write = rat.Project.write

    def write(self, text):
        texts.append(text)
        real_write(self, text)

    rat.Project.write = write
    rat.run = lambda *a, **k: subprocess.CompletedProcess(a, 1, "", "")
    with contextlib.redirect_stdout(io.StringIO()):
        rat.ikea_upside_down(root, data)
    paths = []
    # The test writes some orders more than once (the pictures, the straight-line runs).
    unique = list(dict.fromkeys(t for t in texts if "workflow:" in t and "cage" not in t))
    for i, text in enumerate(unique):
        paths.append(os.path.join(root, "ikea_upside_down", f"workflow_{i + 1}.yaml"))
        with open(paths[-1], "w") as f:
            f.write(text)
    return paths


def box_stl(path, size):
    """An ASCII STL of a closed box centred on the origin (mm)."""
    h = [s / 2 for s in size]
    v = [(h[0] if i & 1 else -h[0], h[1] if i & 2 else -h[1], h[2] if i & 4 else -h[2]) for i in range(8)]
    tris = [(0, 2, 1), (1, 2, 3), (4, 5, 6), (5, 7, 6), (0, 1, 4), (1, 5, 4),
            (2, 6, 3), (3, 6, 7), (0, 4, 2), (2, 4, 6), (1, 3, 5), (3, 7, 5)]
    with open(path, "w") as f:
        f.write("solid box\n")
        for t in tris:
            f.write("facet normal 0 0 0\n outer loop\n")
            for i in t:
                f.write("  vertex %g %g %g\n" % v[i])
            f.write(" endloop\nendfacet\n")
        f.write("endsolid box\n")


def twenty_blocks(root, order):
    """A 20-task project: 20 blocks (30 x 30 x 40 mm) from two rows on the table onto a 5 x 4
    grid on a fixed plate (500 x 400 x 20 mm). With `order`, the workflow runs the tasks in
    that order; without, tcc plans it."""
    d = os.path.join(root, "twenty_blocks" + ("_ordered" if order else ""))
    os.makedirs(os.path.join(d, "meshes"), exist_ok=True)
    box_stl(os.path.join(d, "meshes", "plate.stl"), (500, 400, 20))
    box_stl(os.path.join(d, "meshes", "block.stl"), (30, 30, 40))
    lines = ["tcc: 1", "name: twenty_blocks", "description: 20 blocks onto a plate (bench/motion_bench.py)",
             "parts:", "  plate:", "    mesh: meshes/plate.stl", "    fixed: true",
             "    pose: {position: [0, 0, 10 mm]}", "    features:"]
    slots = [(-160 + 80 * (i % 5), -120 + 80 * (i // 5)) for i in range(20)]
    for i, (x, y) in enumerate(slots):
        lines.append(f"      slot{i + 1}: {{type: plane, axis: [0, 0, 1], position: [{x} mm, {y} mm, 10 mm]}}")
    for i, (x, y) in enumerate(slots):
        sx, sy = -285 + 60 * (i % 10), -300 - 70 * (i // 10)
        lines += [f"  block{i + 1}:", "    mesh: meshes/block.stl",
                  f"    pose: {{position: [{x} mm, {y} mm, 40 mm]}}",
                  f"    start: {{position: [{sx} mm, {sy} mm, 20 mm]}}", "    features:",
                  "      bottom: {type: plane, axis: [0, 0, -1], position: [0, 0, -20 mm]}"]
    lines.append("tasks:")
    for i in range(20):
        lines.append(f"  place{i + 1}: {{type: pick_and_place, part: block{i + 1}, onto: plate.slot{i + 1}}}")
    if order:
        lines += ["workflow:", "  nodes:", "    begin: {kind: initial, next: n1}"]
        for i in range(20):
            nxt = f"n{i + 2}" if i < 19 else "end"
            lines.append(f"    n{i + 1}: {{task: place{i + 1}, next: {nxt}}}")
        lines.append("    end: {kind: final}")
    lines += ["cell:", "  controller: sim", "  tools:", "    gripper: {kind: gripper}", "  agents:",
              "    robot: {kind: robot, model: UR10e, base: {position: [0, -600 mm, 0]}}"]
    path = os.path.join(d, "workflow.yaml")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    return path


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bin", default=os.path.join(ROOT, "build", "bin"))
    ap.add_argument("--runs", type=int, default=3, help="runs of `tcc compile` on the 20-task project")
    ap.add_argument("--data", default=os.path.join(os.path.dirname(ROOT), "shared", "data"))
    ap.add_argument("--repeat", type=int, default=3,
                    help="checks of each project: a transfer's time is the median of its times")
    ap.add_argument("--obstacles", type=int, default=60)
    ap.add_argument("--transfers", type=int, default=12, help="synthetic parts carried (each also a return)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--no-baseline", action="store_true")
    args = ap.parse_args()
    exe = os.path.join(args.bin, "tcc_motion_bench")
    tcc = os.path.join(args.bin, "tcc")
    extra = ["--no-baseline"] if args.no_baseline else []
    project_extra = extra + ["--repeat", str(args.repeat)]
    ok = True
    results = []  # (name, bench output)
    for example in sorted(os.listdir(os.path.join(ROOT, "examples"))):
        wf = os.path.join("examples", example, "workflow.yaml")
        if os.path.exists(os.path.join(ROOT, wf)):
            results.append((example, bench_project(exe, wf, project_extra)))
    with tempfile.TemporaryDirectory() as tmp:
        data = os.path.join(args.data, "assemblies")
        ikea = ikea_upside_down(tmp, data) if os.path.isdir(data) else []
        if ikea:
            merged = {"errors": 0, "transfers": []}
            for i, wf in enumerate(ikea):
                out = bench_project(exe, wf, project_extra)
                merged["errors"] += out["errors"]
                merged["transfers"] += [dict(t, task=f"order{i + 1}/{t['task']}") for t in out["transfers"]]
            results.append((f"ikea_upside_down ({len(ikea)} orders)", merged))
        elif os.path.isdir(os.path.join(data, "ikea_table_lack_0825")):
            print("ikea_upside_down: skipped (tests/scripts/real_assemblies_test.py wrote no workflow with an order)")
        else:
            print(f"ikea_upside_down: skipped (no {os.path.join(data, 'ikea_table_lack_0825')})")
        blocks = twenty_blocks(tmp, order=False)
        blocks_ordered = twenty_blocks(tmp, order=True)
        results.append(("twenty_blocks", bench_project(exe, blocks, project_extra)))
        compile_rows = []
        for name, wf in (("twenty_blocks (tcc plans the order)", blocks),
                         ("twenty_blocks_ordered (workflow gives it)", blocks_ordered)):
            r = repeat([tcc, "compile", "-q", "-o", os.path.join(os.path.dirname(wf), "out"), wf], args.runs)
            check = subprocess.run([tcc, "check", "-q", wf], capture_output=True, text=True)
            good = check.returncode == 0 and r["median_s"] < 2.0
            ok &= check.returncode == 0
            compile_rows.append((name, f"{r['median_s'] * 1000:.0f}", f"{r['min_s'] * 1000:.0f}",
                                 f"{r['peak_rss_mib']:.0f}", "clean" if check.returncode == 0 else "ERRORS",
                                 "yes" if good else "NO"))
        clutter = subprocess.run([exe, "clutter", "--obstacles", str(args.obstacles), "--transfers",
                                  str(args.transfers), "--seed", str(args.seed)] + extra,
                                 capture_output=True, text=True)
        if clutter.returncode != 0:
            raise SystemExit(f"tcc_motion_bench clutter exited {clutter.returncode}: {clutter.stderr[-2000:]}")
        clutter = json.loads(clutter.stdout)

    rows = []
    every = []
    blocks_note = ""
    for name, out in results:
        if out["errors"]:
            print(f"{name}: {out['errors']} error(s) while checking")
            ok = False
        mismatched = [t["task"] for t in planned(out["transfers"]) if "tcc_again" in t and not t["tcc_again"]["same_problem"]]
        if mismatched:
            print(f"{name}: planned again on its own, a problem counts other checks than in the pipeline "
                  f"({mismatched[:5]}): the planner is not deterministic there")
        rows.append(summary_row(name, out["transfers"]))
        if name.startswith("twenty_blocks"):
            plan_s = sum(t["seconds"] for t in planned(out["transfers"]))
            blocks_note = (f"twenty_blocks: CheckProject {out['check_seconds'] * 1000:.0f} ms in the bench, of "
                           f"which planning its {len(planned(out['transfers']))} transfers {plan_s * 1000:.0f} ms")
        elif not name.startswith("ikea"):
            every += [dict(t, task=f"{name}:{t['task']}") for t in out["transfers"]]
    rows.append(summary_row("all examples", every))
    rebuilds = [f"{name} {out['mesh_builds']} for {out['meshes']} meshes and {len(planned(out['transfers']))} transfers"
                for name, out in results if "mesh_builds" in out]
    rows.append(summary_row(f"clutter ({clutter['obstacles']} obstacles)", clutter["transfers"]))
    print(f"transfer planning per transfer (tcc: as CheckProject planned it, median of {args.repeat} checks of "
          "each project, one run in the clutter; OMPL: SimpleSetup + RRTConnect on the same problems with the same "
          "iteration budget, one run)")
    print(table(rows, HEADERS))

    print("meshes prepared for collision queries while checking (lib/collision MeshCache builds): " + "; ".join(rebuilds))
    ts = planned(every)
    median = statistics.median(t["seconds"] for t in ts) if ts else 0
    print(f"goal: median under 50 ms per transfer on the examples: {ms(median)} ms, "
          f"{'met' if median < 0.05 else 'NOT met'}")
    worst = sorted((t for name, out in results for t in
                    [dict(x, task=f"{name}:{x['task']}") for x in planned(out["transfers"])]),
                   key=lambda t: -t["seconds"])[:3]
    for t in worst:
        cost = t.get("tcc_again", {}).get("check_cost")
        where = (f"; the checker's setup {ms(cost['setup_s'])} ms, a Valid check {cost['valid_s'] * 1e6:.0f} us, "
                 f"a Clearance check {cost['clearance_s'] * 1e6:.0f} us" if cost else "")
        if cost and "slowest_obstacle" in cost:
            where += (f" ('{cost['slowest_obstacle']}' alone: {cost['slowest_obstacle_clearance_s'] * 1e6:.0f} us "
                      f"a check)")
        print(f"  slow: {t['task']} ({t['state']}, {t['part'] or 'empty gripper'}): {ms(t['seconds'])} ms, "
              f"{t['checks']} checks, {'straight' if t['straight'] else t['status']}, "
              f"{t['waypoints']} poses, length {t['length'] * 1000:.0f} mm / straight {t['straight_length'] * 1000:.0f} mm"
              f"{where}")
    ct = clutter["transfers"]
    found = [t for t in ct if t["status"] == "found"]
    print(f"clutter: tcc found {len(found)}/{len(ct)} "
          f"({sum(t['straight'] for t in ct)} straight), "
          f"worst {ms(max(t['seconds'] for t in ct))} ms; checks median "
          f"{statistics.median(t['checks'] for t in ct):.0f}, worst {max(t['checks'] for t in ct)}")
    if ct and "baseline" in ct[0]:
        bs = [t["baseline"] for t in ct]
        print(f"clutter: OMPL solved {sum(b['solved'] for b in bs)}/{len(bs)}; checks median "
              f"{statistics.median(b['checks'] for b in bs):.0f}, worst {max(b['checks'] for b in bs)}")
    cc = [t["check_cost"] for t in ct]
    print(f"clutter: tcc's checker per transfer: setup median {ms(statistics.median(c['setup_s'] for c in cc))} ms; "
          f"a Valid check median {statistics.median(c['valid_s'] for c in cc) * 1e6:.0f} us, a Clearance check "
          f"median {statistics.median(c['clearance_s'] for c in cc) * 1e6:.0f} us, worst "
          f"{max(c['clearance_s'] for c in cc) * 1e6:.0f} us")
    print()
    print(blocks_note)
    print(f"tcc compile on a 20-task project (whole process, median of {args.runs} runs after a warm-up; goal < 2 s)")
    print(table(compile_rows, ["", "median ms", "min ms", "peak RSS MiB", "tcc check", "under 2 s"]))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
