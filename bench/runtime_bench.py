#!/usr/bin/env python3
"""tcc-run's simulation speed: simulated seconds per wall-clock second on COMPILED bundles
(`tcc compile examples/<example>/workflow.yaml`: the compressor, and the Cranfield assembly,
whose plates slide over pegs and rest on the table, so that the mesh contact queries dominate)
at the simulator's fixed 1 kHz control rate, whole process timed (bundle and mesh loading
included). The speed is also given per CPU second (user + system), which a loaded machine
disturbs less than the wall clock. The baseline is real time (1x); the goal is at least 200x.
Also reports the run without a trace and with --trace, since the trace is what a user usually
asks for."""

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

EXAMPLES = ("compressor", "cranfield")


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
    return 0


if __name__ == "__main__":
    sys.exit(main())
