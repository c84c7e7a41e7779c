#!/usr/bin/env python3
"""Truthful runs (spec/runtime.md "Goals"): a simulated run reports success only when the
product is built. Every example runs to success with every part within 1 mm and 1 degree of its
assembled pose; and the false successes of issue 14 now fail, with the measured error:
- peg_in_hole with a force spike during the approach: the insertion ends in the air, the peg
  rests on the hole's entry, 15 mm from its seat;
- the airplane with the screw's hole given 170 mm above the real one: the screw falls into its
  hole, the driver spins on nothing up there, and the screw is never tightened."""

import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

FAILURES = []
EXAMPLES = ["airplane", "compressor", "cranfield", "kitting", "peg_in_hole"]


def expect(name, cond, detail=""):
    print(("ok   " if cond else "FAIL ") + name)
    if not cond:
        FAILURES.append(name)
        if detail != "":
            print("     " + str(detail)[:3000])


def run(*args):
    return subprocess.run(list(args), capture_output=True, text=True, timeout=300)


def events(path):
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return [json.loads(line) for line in f if line.strip()]


def simulate(tcc, tcc_run, project, out, *extra):
    k = run(tcc, "compile", project, "-o", out, "-q")
    if k.returncode != 0:
        return k, []
    trace = os.path.join(out, "trace.jsonl")
    # The bundle right after --inject's value, as a user writes it (--inject takes one value).
    r = run(tcc_run, "--sim", "--auto", "-q", "--trace", trace, *extra, os.path.join(out, "bundle.json"))
    return r, events(trace)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--tcc", required=True)
    ap.add_argument("--tcc-run", required=True)
    ap.add_argument("--root", required=True)
    a = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        for name in EXAMPLES:
            project = os.path.join(a.root, "examples", name, "workflow.yaml")
            r, ev = simulate(a.tcc, a.tcc_run, project, os.path.join(tmp, name))
            end = [e for e in ev if e.get("ev") == "end"]
            expect(f"{name}: runs to success", r.returncode == 0 and end and end[-1]["outcome"] == "success",
                   (r.stdout[-1500:], r.stderr[-1500:]))
            if not end:
                continue
            pos, ang = end[-1].get("assembly_error", {}), end[-1].get("assembly_angle_error", {})
            worst = max(pos.values()) if pos else float("inf")
            worst_angle = max(ang.values()) if ang else float("inf")
            expect(f"{name}: every part within 1 mm and 1 deg of its assembled pose "
                   f"(worst {worst * 1000:.3f} mm, {worst_angle:.3f} deg)",
                   worst <= 1e-3 and worst_angle <= 1.0, (pos, ang))
            if name == "airplane":
                # The press pushes the wing (its top at 46 mm) onto the body: the fist stops on
                # the wing, over its screw hole, not 6 mm lower where the seat's plane is.
                # Where it was when `pressed` fired (its exit handler then backs off 5 mm).
                pushed = [e for e in ev if e.get("ev") == "observer" and e.get("path") == "press/push"]
                t = pushed[0]["t"] if pushed else 0
                z = [e["pose"][2] for e in ev if e.get("ev") == "sample" and e["t"] <= t]
                backed = [e for e in ev if e.get("ev") == "call" and e.get("path") == "press/push"
                          and e.get("call") == "retract"]
                expect("airplane: the press stops on the wing's top (46 mm), pressed, and backs off",
                       pushed and pushed[0]["event"] == "pressed" and z and abs(z[-1] - 0.046) < 1e-3
                       and backed and backed[0]["result"] == "done", (pushed, z[-1:] if z else z, backed))
            goals = [g for g in ev if g.get("ev") == "goal"]
            expect(f"{name}: every task post-condition that was measured holds",
                   all(g.get("ok") for g in goals), [g for g in goals if not g.get("ok")])

        # A force spike ends the guarded approach 15 mm above the hole; the insertion travels its
        # length in the air and the peg, released, rests on the hole's entry.
        project = os.path.join(a.root, "examples", "peg_in_hole", "workflow.yaml")
        r, ev = simulate(a.tcc, a.tcc_run, project, os.path.join(tmp, "spike"),
                         "--inject", "force_spike@approach+0.5")
        end = [e for e in ev if e.get("ev") == "end"]
        goals = [g for g in ev if g.get("ev") == "goal" and g.get("task") == "insert_peg"]
        expect("peg_in_hole with a force spike in the approach: the run fails (exit 1)",
               r.returncode == 1 and end and end[-1]["outcome"] == "failure", (r.stdout[-800:], end))
        expect("... on the post-condition, the peg 10 mm or more from its seat, not in the hole",
               goals and goals[-1]["ok"] is False and goals[-1]["position_error"] > 0.01 and
               "not seated" in goals[-1].get("reason", ""), goals)
        expect("... and the end event says where the peg is",
               end and end[-1]["assembly_error"].get("peg", 0) > 0.01, end[-1:] if end else end)

        # A jam (an injected timeout in the insertion): the insert state's exit handler opens
        # the gripper (on_failure: open), so the cell is left with the peg let go at the hole.
        r, ev = simulate(a.tcc, a.tcc_run, project, os.path.join(tmp, "jam"), "--inject", "timeout@insert+0.05")
        end = [e for e in ev if e.get("ev") == "end"]
        calls = [e for e in ev if e.get("ev") == "call" and e.get("exit_handler") and e.get("path") == "insert_peg/insert"]
        robot = end[-1].get("robot", {}) if end else {}
        expect("peg_in_hole jammed: the run fails, the exit handler opened the gripper, nothing is held",
               r.returncode == 1 and calls and calls[0].get("result") == "done" and
               robot.get("gripper") == "open" and robot.get("holding") == "", (calls, robot))

        # The first screw's hole given 170 mm above the wing's hole.
        air = os.path.join(tmp, "airplane_high")
        shutil.copytree(os.path.join(a.root, "examples", "airplane"), air)
        path = os.path.join(air, "workflow.yaml")
        text = open(path).read()
        text2 = text.replace("bind: {hole: wing.hole1,", "bind: {hole: high_hole,")
        text2 = re.sub(r"(\n    away: .*\n)", r"\1    high_hole: {type: pose, value: {position: [0, 0, 216 mm]}}\n", text2)
        expect("the airplane project is edited (hole binding, flow parameter)",
               text2 != text and "high_hole: {type: pose" in text2)
        open(path, "w").write(text2)
        r, ev = simulate(a.tcc, a.tcc_run, path, os.path.join(air, "out"))
        end = [e for e in ev if e.get("ev") == "end"]
        drive = [e for e in ev if e.get("ev") == "exit" and e.get("path") == "screw_a/fasten/drive"]
        dialog = [e for e in ev if e.get("ev") == "dialog"]
        expect("airplane, screw hole taught 170 mm too high: the drive times out (nothing to drive)",
               drive and drive[0]["outcome"] == "timeout", drive)
        expect("... --auto answers the dialog with its default, abort, and the run fails (exit 1)",
               dialog and dialog[0].get("answer") == "abort" and r.returncode == 1 and end and
               end[-1]["outcome"] != "success", (dialog, r.stdout[-800:]))
        # An operator who answers `continue`: the post-condition still finds the screw loose.
        answers = os.path.join(air, "continue.yaml")
        open(answers, "w").write("dialogs: [continue]\n")
        trace = os.path.join(air, "continue.jsonl")
        r = run(a.tcc_run, "--sim", "-q", "--answers", answers, "--trace", trace,
                os.path.join(air, "out", "bundle.json"))
        ev = events(trace)
        end = [e for e in ev if e.get("ev") == "end"]
        goals = [g for g in ev if g.get("ev") == "goal" and g.get("task") == "screw_a/fasten"]
        expect("... answered continue: the fasten task fails its post-condition, the screw was not tightened",
               goals and goals[-1]["ok"] is False and "not tightened" in goals[-1].get("reason", ""), goals)
        expect("... and the run fails (exit 1)", r.returncode == 1 and end and end[-1]["outcome"] != "success",
               (r.stdout[-800:], end[-1:] if end else end))
    print(f"{len(FAILURES)} failure(s)")
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
