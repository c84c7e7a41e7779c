#!/usr/bin/env python3
"""tcc-run's simulation speed: simulated seconds per wall-clock second on COMPILED bundles
(`tcc compile examples/<example>/workflow.yaml`, every example) at the simulator's fixed 1 kHz
control rate, whole process timed (bundle and mesh loading included). The speed is also given
per CPU second (user + system), which a loaded machine disturbs less than the wall clock. The
baseline is real time (1x); the goal is at least 200x with --trace, the worst example counts.
Also reports the run without a trace, and the compressor's insertions as seed 001 Fig. 7 shows
them: the commanded force against the measured one (the plateau when seated, the entry spike,
the friction deeper in, the stick-slip drops)."""

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)
from common import table  # noqa: E402

EXAMPLES = ("airplane", "compressor", "cranfield", "kitting", "peg_in_hole")


def run_timed(cmd):
    """Runs cmd once; returns (wall seconds, CPU seconds, exit code)."""
    start = time.perf_counter()
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    _, status, usage = os.wait4(p.pid, 0)
    wall = time.perf_counter() - start
    return wall, usage.ru_utime + usage.ru_stime, os.waitstatus_to_exitcode(status)


def simulated_seconds(run_tool, bundle, tmp, example):
    trace = os.path.join(tmp, "trace.jsonl")
    p = subprocess.run([run_tool, "--sim", "--auto", "-q", "--trace", trace, bundle], capture_output=True, text=True)
    if p.returncode != 0:
        raise SystemExit(f"tcc-run failed on the compiled {example} bundle (exit {p.returncode}):\n{p.stdout}{p.stderr}")
    end = None
    with open(trace) as f:
        for line in f:
            e = json.loads(line)
            if e.get("ev") == "end":
                end = e
    return end["t"], end.get("outcome")


def insertion_forces(trace):
    """Per cylinder_insert state: commanded force, the measured plateau (the last 0.1 s before
    `inserted` fired), the entry spike (first tenth), the late friction (second half, before the
    seat) and the number of drops of more than 0.5 N between samples in the first quarter."""
    events = [json.loads(line) for line in open(trace)]
    rows = []
    for e in events:
        if e.get("ev") != "config" or "insertion_force" not in e.get("config", {}):
            continue
        path = e["path"]
        t0 = e["t"]
        fired = [x["t"] for x in events if x.get("ev") == "observer" and x.get("path") == path]
        t1 = fired[0] if fired else t0
        fz = [(x["t"], -x["wrench"][2]) for x in events
              if x.get("ev") == "sample" and x.get("wrench") and t0 <= x["t"] <= t1]
        if not fz:
            continue
        span = t1 - t0
        plateau = [f for t, f in fz if t >= t1 - 0.1]
        early = max([f for t, f in fz if t < t0 + 0.1 * span] or [0])
        late = max([f for t, f in fz if t0 + 0.5 * span < t < t1 - 0.3] or [0])
        drops = sum(1 for (ta, a), (tb, b) in zip(fz, fz[1:]) if tb < t0 + 0.25 * span and b < a - 0.5)
        commanded = -e["config"]["insertion_force"]
        measured = statistics.mean(plateau)
        rows.append([path, f"{commanded:.2f}", f"{measured:.2f}", f"{100 * (measured - commanded) / commanded:+.1f}%",
                     f"{early:.1f}", f"{late:.1f}", str(drops), f"{span:.2f}"])
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--bin", default=os.path.join(ROOT, "build", "bin"))
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--examples", nargs="*", default=list(EXAMPLES), choices=EXAMPLES)
    a = ap.parse_args()
    tcc, run_tool = os.path.join(a.bin, "tcc"), os.path.join(a.bin, "tcc-run")
    rows, outcomes = [], []
    with tempfile.TemporaryDirectory() as tmp:
        for example in a.examples:
            out = os.path.join(tmp, example)
            p = subprocess.run([tcc, "compile", "-q", "-o", out, os.path.join(ROOT, "examples", example, "workflow.yaml")],
                               capture_output=True, text=True)
            if p.returncode != 0:
                raise SystemExit(f"tcc compile {example} failed:\n" + p.stdout + p.stderr)
            bundle = os.path.join(out, "bundle.json")
            sim_s, outcome = simulated_seconds(run_tool, bundle, tmp, example)
            outcomes.append(f"{example} {outcome}")
            if example == "compressor":
                forces = insertion_forces(os.path.join(tmp, "trace.jsonl"))
            for label, extra in (("no trace", []), ("--trace", ["--trace", os.path.join(tmp, "t.jsonl")])):
                cmd = [run_tool, "--sim", "--auto", "-q", *extra, bundle]
                run_timed(cmd)  # warm-up
                walls, cpus = [], []
                for _ in range(a.runs):
                    w, c, code = run_timed(cmd)
                    if code != 0:
                        raise SystemExit(f"{' '.join(cmd)} exited {code}")
                    walls.append(w)
                    cpus.append(c)
                med, cpu = statistics.median(walls), statistics.median(cpus)
                rows.append([example, label, f"{sim_s:.3f}", f"{int(round(sim_s * 1000))}", f"{med * 1000:.0f}",
                             f"{sim_s / med:.0f}x", f"{sim_s / min(walls):.0f}x", f"{cpu * 1000:.0f}",
                             f"{sim_s / cpu:.0f}x"])
    print(f"compiled bundles, 1 kHz, outcomes: {', '.join(outcomes)}; {a.runs} runs (median and best); "
          "baseline: real time 1x, goal >= 200x")
    print(table(rows, ["bundle", "run", "simulated s", "cycles", "wall ms (median)", "speed (median)",
                       "speed (best)", "CPU ms (median)", "speed (CPU)"]))
    traced = [r for r in rows if r[1] == "--trace"]
    if traced:
        worst = min(traced, key=lambda r: float(r[5][:-1]))
        print(f"worst with --trace: {worst[0]} at {worst[5]} (median)")
    if "compressor" in a.examples:
        print("\nthe compressor's insertions (N; seed 001 Tab. II commands -31.1 and -33.5 N):")
        print(table(forces, ["state", "commanded", "measured plateau", "error", "entry spike",
                             "late friction", "stick-slip drops", "insertion s"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
