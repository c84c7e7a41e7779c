#!/usr/bin/env python3
"""Every shipped example's robots are within reach and limits (spec/format.md "Robot models").

For each examples/*/workflow.yaml: every robot agent names a model of spec/std/robots.yaml and
a base; `tcc check` reports no robot diagnostic (TCC1060..TCC1069, the unchecked note
included); and, recomputed here from the compiled bundle's folded state machines, every
constant target pose lies within the model's reach of the base and on or above the table, and
every speed within the model's tool speed. Then the check has to fire on the real example:
with the base moved 2 m away, `tcc check` is exit 1 with out-of-reach (TCC1061) naming a task
and a state, located in the workflow file."""

import argparse
import glob
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

import yaml

FAILURES = []
UNITS = {"m": 1.0, "mm": 1e-3, "cm": 1e-2, "kg": 1.0, "g": 1e-3, "m/s": 1.0, "mm/s": 1e-3,
         "N": 1.0, "m/s^2": 1.0}


def expect(name, cond, detail=""):
    print(("ok   " if cond else "FAIL ") + name)
    if not cond:
        FAILURES.append(name)
        if detail:
            print(detail[:3000])


def quantity(v):
    if isinstance(v, (int, float)):
        return float(v)
    m = re.fullmatch(r"\s*([-+0-9.eE]+)\s*(\S*)\s*", str(v))
    return float(m.group(1)) * UNITS[m.group(2) or "m"]


def robot_agents(workflow):
    cell = workflow.get("cell") or {}
    agents = cell.get("agents") or {}
    out = {}
    for name, a in agents.items():
        kind = (a or {}).get("kind", "human" if name == "human" else "robot")
        if kind == "robot":
            out[name] = a or {}
    return out, quantity((cell.get("table") or {}).get("height", 0))


def poses_and_speeds(bundle):
    """(task, state, key, position) of every constant pose; (task, state, speed m/s)."""
    poses, speeds = [], []

    def walk(task, fsm):
        for s in fsm.get("states", []):
            for k, v in (s.get("config") or {}).items():
                if isinstance(v, dict) and v.get("type") == "pose" and isinstance(v.get("value"), dict):
                    poses.append((task, s["name"], k, v["value"]["position"]))
                if isinstance(v, dict) and v.get("unit") == "m/s" and isinstance(v.get("value"), (int, float)):
                    speeds.append((task, s["name"], v["value"]))
            if s.get("fsm"):
                walk(task, s["fsm"])

    for t in bundle["tasks"]:
        walk(t["name"], t["fsm"])
    return poses, speeds


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--tcc", required=True)
    ap.add_argument("--root", required=True)
    args = ap.parse_args()
    args.tcc = os.path.abspath(args.tcc)
    with open(os.path.join(args.root, "spec/std/robots.yaml")) as f:
        models = yaml.safe_load(f)["robots"]
    examples = sorted(glob.glob(os.path.join(args.root, "examples/*/workflow.yaml")))
    expect("there are examples with workflows", len(examples) >= 5, str(examples))
    for wf in examples:
        ex = os.path.basename(os.path.dirname(wf))
        with open(wf) as f:
            workflow = yaml.safe_load(f)
        robots, table = robot_agents(workflow)
        expect(f"{ex}: the cell has a robot", len(robots) >= 1)
        for name, a in robots.items():
            expect(f"{ex}: robot {name} names a standard model", a.get("model") in models, str(a))
            expect(f"{ex}: robot {name} has a base", "base" in a, str(a))
        p = subprocess.run([args.tcc, "check", "--color=never", wf], capture_output=True, text=True)
        robot_codes = re.findall(r"\[TCC106\d\]", p.stderr)  # 1060-1069: robot models
        expect(f"{ex}: tcc check is clean of robot diagnostics", p.returncode == 0 and not robot_codes,
               p.stderr)
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "out")
            c = subprocess.run([args.tcc, "compile", "--color=never", "-o", out, "--emit", "bundle", wf],
                               capture_output=True, text=True)
            expect(f"{ex}: compiles", c.returncode == 0, c.stderr)
            if c.returncode != 0:
                continue
            with open(os.path.join(out, "bundle.json")) as f:
                bundle = json.load(f)
        poses, speeds = poses_and_speeds(bundle)
        expect(f"{ex}: the bundle has target poses", len(poses) > 0)
        for name, a in robots.items():
            m = models[a["model"]]
            reach = quantity(m["reach"])
            base = [quantity(x) for x in a["base"]["position"]]
            tool = quantity(a.get("tool_length", 0))
            far = max(poses, key=lambda q: math.dist(q[3], base))
            d = math.dist(far[3], base)
            # tool_length 0 in every example: the flange is the tool centre point.
            expect(f"{ex}: {name} ({a['model']}) reaches every target: farthest {far[0]}/{far[1]} "
                   f"{d * 1000:.1f} mm <= {reach * 1000:.0f} mm", tool == 0 and d <= reach)
            low = min(poses, key=lambda q: q[3][2])
            expect(f"{ex}: no target below the table: lowest {low[0]}/{low[1]} z = {low[3][2] * 1000:.1f} mm",
                   low[3][2] >= table - 1e-6)
            fast = max(s[2] for s in speeds) if speeds else 0
            expect(f"{ex}: fastest motion {fast} m/s <= {m['tcp_speed']}", fast <= quantity(m["tcp_speed"]))

        # The same example with its robot 2 m away: out of reach, with the task and the state.
        with tempfile.TemporaryDirectory() as tmp:
            copy = os.path.join(tmp, ex)
            shutil.copytree(os.path.dirname(wf), copy)
            moved = os.path.join(copy, "workflow.yaml")
            with open(moved) as f:
                text = f.read()
            text, n = re.subn(r"base: \{position: \[[^\]]*\]\}", "base: {position: [2000 mm, 0, 0]}", text)
            expect(f"{ex}: the base can be moved for the negative check", n >= 1)
            with open(moved, "w") as f:
                f.write(text)
            p = subprocess.run([args.tcc, "check", "--color=never", moved], capture_output=True, text=True,
                               cwd=copy)
            hit = re.search(r"workflow\.yaml:\d+:\d+: error: task '[^']+', state '[^']+': the \w+ at .* is out "
                            r"of reach: it is ([0-9.]+) mm from the base .*\[TCC1061\]", p.stderr)
            expect(f"{ex}: with the base 2 m away, tcc check reports out-of-reach at the task", p.returncode == 1
                   and hit is not None, p.stderr)
            if hit:
                expect(f"{ex}: the reported distance is over the reach", float(hit.group(1)) > 850, hit.group(0))
    print(f"{len(FAILURES)} failures")
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
