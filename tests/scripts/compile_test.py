#!/usr/bin/env python3
"""`tcc compile` on every example: the outputs exist, the URScript passes the URScript check,
the bundle validates against `tcc schema bundle` (when that schema exists), the compiled
bundle runs to success in `tcc-run --sim --auto --trace` (the compressor's guarded approach ends
on its force observer and the trace records wrenches) and its trace replays, compiling twice —
the second time from another working directory — gives byte-identical outputs, the transfer
paths drawn in scene.glb and report.html are the bundle's (transfer_pictures.py), and an
unwritable output folder is exit 2 with a message."""

import argparse
import filecmp
import glob
import json
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import transfer_pictures  # noqa: E402
import urscript_check  # noqa: E402

FAILURES = []

# Examples whose compiled bundle cannot run to success yet, and why (printed, not hidden).
KNOWN_RUN_GAPS = {}


def expect(name, cond, detail=""):
    print(("ok   " if cond else "FAIL ") + name)
    if not cond:
        FAILURES.append(name)
        if detail:
            print(detail[:4000])


def tree(root):
    out = {}
    for dirpath, _, files in os.walk(root):
        for f in files:
            p = os.path.join(dirpath, f)
            with open(p, "rb") as fh:
                out[os.path.relpath(p, root)] = fh.read()
    return out


def read_trace(path):
    events = []
    with open(path) as f:
        for line in f:
            events.append(json.loads(line))
    return events


def check_run(ex, run_tool, out):
    """Runs the compiled bundle in the simulation and checks the trace."""
    trace = os.path.join(os.path.dirname(out), "run.jsonl")  # outside `out`, which is compared
    p = subprocess.run([run_tool, "--sim", "--auto", "--color=never", "--trace", trace, os.path.join(out, "bundle.json")],
                       capture_output=True, text=True, timeout=600)
    expect(f"{ex}: tcc-run --sim --auto exits 0", p.returncode == 0, p.stdout[-3000:] + p.stderr[-3000:])
    if not os.path.exists(trace):
        expect(f"{ex}: tcc-run wrote the trace", False)
        return
    events = read_trace(trace)
    end = [e for e in events if e.get("ev") == "end"]
    expect(f"{ex}: the run ends on success", len(end) == 1 and end[0].get("outcome") == "success",
           json.dumps(end[-1] if end else events[-1:])[:2000])
    samples = [e for e in events if e.get("ev") == "sample"]
    expect(f"{ex}: the trace samples poses and wrenches", samples and all("wrench" in e and "pose" in e for e in samples))
    if ex == "compressor":
        approaches = [e for e in events if e.get("ev") == "exit" and e.get("path", "").endswith("/approach")]
        observers = [e for e in events if e.get("ev") == "observer" and e.get("path", "").endswith("/approach")]
        # The approach stops at the bore's mouth (spec/std/skills/composed.yaml), before the
        # fit's drag: on reaching it, not on a contact force; the insertion then seats the rotor.
        expect("compressor: every guarded approach reaches the bore's mouth without a contact",
               approaches and all(e.get("outcome") == "reached" for e in approaches)
               and observers and all(e.get("kind") == "reached" for e in observers),
               json.dumps(approaches + observers)[:2000])
        errors = end[0].get("assembly_error", {}) if end else {}
        expect("compressor: both rotors end seated (within 0.3 mm of their assembled pose)",
               all(errors.get(r, 1) <= 3e-4 for r in ("small_rotor", "big_rotor")), errors)
        expect("compressor: the trace records contact wrenches",
               any(abs(e["wrench"][2]) > 5 for e in samples))
    r = subprocess.run([run_tool, "--replay", trace], capture_output=True, text=True)
    expect(f"{ex}: the trace replays as the run printed it", r.returncode == 0 and r.stdout == p.stdout,
           r.stderr[-2000:])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--tcc", required=True)
    ap.add_argument("--tcc-run", help="tcc-run (default: next to tcc)")
    ap.add_argument("--root", required=True)
    ap.add_argument("examples", nargs="*")
    a = ap.parse_args()
    tcc = os.path.abspath(a.tcc)
    run_tool = os.path.abspath(a.tcc_run) if a.tcc_run else os.path.join(os.path.dirname(tcc), "tcc-run")
    root = os.path.abspath(a.root)
    examples = a.examples or sorted(os.path.basename(os.path.dirname(p)) for p in glob.glob(os.path.join(root, "examples", "*", "workflow.yaml")))
    schema = None
    s = subprocess.run([tcc, "schema", "bundle"], capture_output=True, text=True)
    if s.returncode == 0:
        import jsonschema
        schema = jsonschema.Draft7Validator(json.loads(s.stdout))
    for ex in examples:
        wf = os.path.join(root, "examples", ex, "workflow.yaml")
        with tempfile.TemporaryDirectory() as d1, tempfile.TemporaryDirectory() as d2:
            p = subprocess.run([tcc, "compile", wf, "-o", os.path.join(d1, "out")], cwd=root, capture_output=True, text=True)
            expect(f"{ex}: compiles", p.returncode == 0, p.stdout + p.stderr)
            if p.returncode != 0:
                continue
            out = os.path.join(d1, "out")
            expect(f"{ex}: bundle.json written", os.path.exists(os.path.join(out, "bundle.json")))
            scripts = glob.glob(os.path.join(out, "*.script"))
            expect(f"{ex}: one URScript program", len(scripts) == 1)
            for sc in scripts:
                try:
                    with open(sc) as f:
                        urscript_check.check(f.read())
                    expect(f"{ex}: URScript is valid", True)
                except urscript_check.Problem as e:
                    expect(f"{ex}: URScript is valid", False, str(e))
            glb = os.path.join(out, "scene.glb")
            expect(f"{ex}: scene.glb written", os.path.exists(glb))
            if os.path.exists(glb):
                v = subprocess.run(["node", os.path.join(HERE, "validate_gltf.js"), os.path.join(root, ".tcc-tools"), glb],
                                   capture_output=True, text=True)
                expect(f"{ex}: scene.glb passes the Khronos glTF validator without warnings",
                       v.returncode == 0 and " 0 errors, 0 warnings" in v.stdout, v.stdout + v.stderr)
                transfer_pictures.check(out, expect, ex)
            if schema:
                with open(os.path.join(out, "bundle.json")) as f:
                    errors = list(schema.iter_errors(json.load(f)))
                expect(f"{ex}: bundle validates against tcc schema bundle", not errors,
                       "\n".join(f"{list(e.path)}: {e.message}" for e in errors[:10]))
            if ex in KNOWN_RUN_GAPS:
                print(f"skip {ex}: tcc-run --sim: {KNOWN_RUN_GAPS[ex]}")
            else:
                check_run(ex, run_tool, out)
            # Again, from another working directory, with a relative path to the workflow.
            rel = os.path.relpath(wf, d2)
            p2 = subprocess.run([tcc, "compile", rel, "-o", "out"], cwd=d2, capture_output=True, text=True)
            expect(f"{ex}: compiles from another folder", p2.returncode == 0, p2.stdout + p2.stderr)
            t1, t2 = tree(out), tree(os.path.join(d2, "out"))
            same = t1 == t2
            diff = sorted(k for k in set(t1) | set(t2) if t1.get(k) != t2.get(k))
            expect(f"{ex}: byte-identical outputs ({len(t1)} files)", same, "differs: " + ", ".join(diff))
    with tempfile.TemporaryDirectory() as d:
        blocker = os.path.join(d, "file")
        open(blocker, "w").close()
        wf = os.path.join(root, "examples", examples[0], "workflow.yaml")
        p = subprocess.run([tcc, "compile", wf, "-o", os.path.join(blocker, "out")], capture_output=True, text=True)
        expect("an unwritable output folder is exit 2", p.returncode == 2 and "cannot create the output folder" in p.stderr, p.stderr)
        expect("nothing half-written", not os.path.exists(os.path.join(blocker, "out")))
    print(f"{len(FAILURES)} failure(s)")
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
