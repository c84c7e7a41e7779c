#!/usr/bin/env python3
"""End-to-end tests of tcc-run: every hand-written bundle runs to success in the simulator with
--auto --trace; the compressor's guarded approaches end on their force observers and the trace
records wrenches; each injected fault ends in its designed outcome with every exit handler
run; traces replay and plot; teach-in writes mergeable values; usage errors; the UR backend
against loopback endpoints; the bundle schema; determinism."""

import argparse
import glob
import json
import os
import shutil
import socket
import subprocess
import sys
import tempfile
import threading
import time
import xml.etree.ElementTree as ET

import jsonschema
import yaml

FAILURES = []


def expect(name, cond, detail=""):
    print(("ok   " if cond else "FAIL ") + name, flush=True)
    if not cond:
        FAILURES.append(name)
        if detail:
            print(str(detail)[:4000])


def run(tool, *args, timeout=120, stdin=None):
    env = dict(os.environ, NO_COLOR="1", LC_ALL="C")
    return subprocess.run([tool] + list(args), capture_output=True, text=True, timeout=timeout, env=env,
                          stdin=stdin if stdin is not None else subprocess.DEVNULL)


def read_trace(path):
    with open(path) as f:
        return [json.loads(line) for line in f]


def exits_balanced(events):
    """Every entered state has one exit handler and one exit, in the right order."""
    open_states = []
    for e in events:
        if e["ev"] == "enter" and e.get("kind") != "final":
            open_states.append([e["path"], False])
        elif e["ev"] == "exit_handler" and open_states and e["path"] == open_states[-1][0]:
            open_states[-1][1] = True
        elif e["ev"] == "exit" and e.get("path") and open_states and e["path"] == open_states[-1][0]:
            if not open_states[-1][1]:
                return False, f"{e['path']} exited without its exit handler"
            open_states.pop()
    return not open_states, f"never exited: {open_states}"


def outcome_of(events, path):
    out = None
    for e in events:
        if e["ev"] == "exit" and e.get("path") == path:
            out = e["outcome"]
    return out


def test_bundles(run_tool, root, tmp):
    bundles = sorted(glob.glob(os.path.join(root, "tests/runtime/bundles/*/bundle.json")) +
                     glob.glob(os.path.join(root, "tests/runtime/bundles/rules/*.json")))
    for b in bundles:
        name = os.path.relpath(b, os.path.join(root, "tests/runtime/bundles"))
        trace = os.path.join(tmp, name.replace("/", "_") + ".jsonl")
        p = run(run_tool, b, "--sim", "--auto", "--trace", trace)
        ok = p.returncode == 0
        events = read_trace(trace) if os.path.exists(trace) else []
        end = events[-1] if events else {}
        expect(f"{name} runs to success with --sim --auto --trace", ok and end.get("ev") == "end" and end.get("outcome") == "success",
               p.stdout[-2000:] + p.stderr)
        balanced, why = exits_balanced(events)
        expect(f"{name}: every state ran its exit handler", balanced, why)
    return bundles


def test_compressor(run_tool, root, tmp):
    b = os.path.join(root, "tests/runtime/bundles/compressor/bundle.json")
    trace = os.path.join(tmp, "compressor.jsonl")
    p = run(run_tool, b, "--sim", "--auto", "--trace", trace, "--plot", os.path.join(tmp, "compressor.svg"),
            "--plot-task", "insert_bigrotor")
    events = read_trace(trace)
    for task in ("insert_littlerotor", "insert_bigrotor"):
        fired = [e for e in events if e["ev"] == "observer" and e.get("path") == f"{task}/approach"]
        expect(f"compressor: {task}'s guarded approach ends on its force observer",
               len(fired) == 1 and fired[0]["kind"] == "force_above" and outcome_of(events, f"{task}/approach") == "contact",
               fired)
    t0 = next(e["t"] for e in events if e["ev"] == "enter" and e["path"] == "insert_bigrotor/insert")
    t1 = next(e["t"] for e in events if e["ev"] == "exit" and e["path"] == "insert_bigrotor/insert")
    wrenches = [e["wrench"] for e in events if e["ev"] == "sample" and t0 < e["t"] < t1 and e["wrench"]]
    expect("compressor: the trace records wrenches at 100 Hz during the insertion",
           len(wrenches) >= (t1 - t0) * 100 - 2 and min(w[2] for w in wrenches) < -10, len(wrenches))
    expect("compressor: the dither shows as bounded torques about x and y",
           0.5 < max(abs(w[3]) for w in wrenches) <= 1.34, max(abs(w[3]) for w in wrenches))
    svg = os.path.join(tmp, "compressor.svg")
    try:
        tree = ET.parse(svg)
        expect("compressor: --plot writes a self-contained SVG", tree.getroot().tag.endswith("svg") and "href" not in open(svg).read())
    except (ET.ParseError, OSError) as e:
        expect("compressor: --plot writes a self-contained SVG", False, e)
    trace2 = os.path.join(tmp, "compressor2.jsonl")
    run(run_tool, b, "--sim", "--auto", "--trace", trace2)
    expect("compressor: two runs write byte-identical traces", open(trace, "rb").read() == open(trace2, "rb").read())
    return trace, p.stdout


FAULTS = [
    # (injection, state, designed outcome of the state, run succeeds?)
    ("timeout@insert_littlerotor/insert", "insert_littlerotor/insert", "timeout", False),
    ("collision@insert_littlerotor/postgrasp", "insert_littlerotor/postgrasp", "collision", False),
    ("force_spike@insert_littlerotor/approach+0.5", "insert_littlerotor/approach", "contact", None),
    ("force_spike@place_lid/preplace", "place_lid/preplace", "force_exceeded", False),
    ("sensor_dropout@insert_bigrotor/insert+1", "insert_bigrotor/insert", "aborted", False),
    ("gripper_fail@insert_littlerotor/grasp", "insert_littlerotor/grasp", "reached", False),
    ("user_abort@insert_bigrotor/insert+1", "insert_bigrotor/insert", "aborted", False),
]


def test_faults(run_tool, root, tmp):
    b = os.path.join(root, "tests/runtime/bundles/compressor/bundle.json")
    for spec, state, designed, succeeds in FAULTS:
        trace = os.path.join(tmp, "fault_" + spec.split("@")[0] + ".jsonl")
        p = run(run_tool, b, "--sim", "--auto", "--inject", spec, "--trace", trace)
        events = read_trace(trace)
        end = events[-1]
        balanced, why = exits_balanced(events)
        injected = any(e["ev"] == "inject" and not e.get("expired") for e in events)
        ok_exit = (p.returncode == 1) if succeeds is False else (p.returncode in (0, 1))
        expect(f"--inject {spec}: {state} ends on {designed}", injected and outcome_of(events, state) == designed,
               [e for e in events if e.get("path") == state][-3:])
        expect(f"--inject {spec}: every exit handler ran, the robot is at rest, exit {p.returncode}",
               balanced and ok_exit and end["ev"] == "end" and end["robot"]["moving"] is False
               and end["robot"]["force_mode"] is False, why + p.stdout[-500:] + p.stderr)
        if spec.startswith("gripper_fail"):
            calls = [e for e in events if e["ev"] == "call"]
            expect("--inject gripper_fail: the close call fails and the task ends aborted",
                   calls and calls[0]["result"] == "failed" and end["outcome"] == "aborted", calls[:1] + [end])


def test_replay(run_tool, tmp, trace, live_stdout):
    p = run(run_tool, "--replay", trace, "--plot", os.path.join(tmp, "replay.svg"))
    expect("--replay prints the run as it was printed live", p.returncode == 0 and p.stdout == live_stdout,
           (p.returncode, p.stdout[:500], live_stdout[:500], p.stderr))
    expect("--replay --plot writes the SVG", os.path.exists(os.path.join(tmp, "replay.svg")))
    cut = os.path.join(tmp, "cut.jsonl")
    data = open(trace).read()
    with open(cut, "w") as f:
        f.write(data[: len(data) // 2])
    p = run(run_tool, "--replay", cut)
    expect("--replay of a trace cut short (a crash) prints what it has and exits 1",
           p.returncode == 1 and "cut short" in p.stdout and ("skipped" in p.stderr or data[len(data) // 2 - 1] == "\n"),
           p.stdout[-300:] + p.stderr)


def test_teach(run_tool, root, tmp):
    b = os.path.join(root, "tests/runtime/bundles/screwing/bundle.json")
    answers = os.path.join(tmp, "answers.yaml")
    with open(answers, "w") as f:
        f.write("teach:\n"
                "  - {param: screw_pose, value: 'pose([0.4 m, 0.1 m, 60 mm], [180 deg, 0 deg, 0 deg])'}\n"
                "  - 'pose([0.4 m, 0.1 m, 33.5 mm], [180 deg, 0 deg, 0 deg])'\n"
                "trials: [no, yes]\n")
    taught = os.path.join(tmp, "taught.yaml")
    trace = os.path.join(tmp, "teach.jsonl")
    p = run(run_tool, b, "--sim", "--teach", "--answers", answers, "--taught", taught, "--trace", trace)
    events = read_trace(trace)
    teach = [e for e in events if e["ev"] == "teach"]
    trials = [e for e in events if e["ev"] == "trial"]
    expect("--teach: asked twice where move_to needs it, tried twice, confirmed", p.returncode == 0 and len(teach) == 2
           and [t["answer"] for t in trials] == ["no", "yes"], p.stdout[-1500:] + p.stderr)
    try:
        doc = yaml.safe_load(open(taught))
        pose = doc["tasks"]["screw_m4"]["params"]["screw_pose"]
        expect("--taught writes the confirmed value as workflow YAML", pose["position"][2] == "0.0335 m", pose)
        # Merging into a workflow: the taught params go under tasks.<task>.params.
        workflow = {"tcc": 1, "tasks": {"screw_m4": {"type": "screw", "params": {"torque": "2.5 N*m"}}}}
        for task, body in doc["tasks"].items():
            workflow["tasks"].setdefault(task, {}).setdefault("params", {}).update(body["params"])
        expect("the taught file merges into tasks.<task>.params",
               set(workflow["tasks"]["screw_m4"]["params"]) == {"torque", "screw_pose"})
    except (OSError, KeyError, TypeError, yaml.YAMLError) as e:
        expect("--taught writes the confirmed value as workflow YAML", False, e)
    p = run(run_tool, b, "--sim", "--teach")
    expect("--teach without answers on a closed stdin aborts cleanly (exit 1, no hang)",
           p.returncode == 1 and "end of input" in p.stdout + p.stderr, p.stdout[-300:] + p.stderr)


def test_usage(run_tool, root):
    b = os.path.join(root, "tests/runtime/bundles/compressor/bundle.json")
    p = run(run_tool, "--help")
    expect("--help documents backends, faults, files, exit codes and that no robot is reachable",
           p.returncode == 0 and all(s in p.stdout for s in ("--sim", "--robot", "sensor_dropout", "--answers", "Exit codes", "No robot")),
           p.stdout)
    cases = [
        ("no backend", [b]),
        ("two backends", [b, "--sim", "--check"]),
        ("an unknown state in --inject", [b, "--sim", "--inject", "timeout@insrt"]),
        ("an unknown fault kind", [b, "--sim", "--inject", "earthquake@insert"]),
        ("a bad --robot URL", [b, "--robot", "tcp://x"]),
        ("a missing bundle", ["no/such/bundle.json", "--sim"]),
        ("a missing answers file", [b, "--sim", "--answers", "no_such.yaml"]),
    ]
    for name, args in cases:
        p = run(run_tool, *args)
        expect(f"usage: {name} exits 2", p.returncode == 2, p.stdout[-300:] + p.stderr)
    p = run(run_tool, b, "--sim", "--inject", "timeout@insrt")
    expect("--inject suggests the state", "did you mean 'insert'" in p.stderr, p.stderr)
    folder = os.path.dirname(b)
    p = run(run_tool, folder, "--check")
    expect("the folder tcc compile wrote names its bundle.json",
           p.returncode == 0 and p.stdout.startswith(os.path.join(folder, "bundle.json") + ": valid bundle"),
           p.stdout + p.stderr)
    p = run(run_tool, os.path.dirname(folder), "--check")
    expect("a folder without bundle.json is an unreadable input (exit 2)",
           p.returncode == 2 and "is a directory" in p.stderr, p.stdout + p.stderr)


class FakeController:
    """A loopback endpoint: `greet` bytes are sent on accept, everything received is kept."""

    def __init__(self, greet=b"", read=True, backlog=8):
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
        self.sock.bind(("127.0.0.1", 0))
        self.sock.listen(backlog)
        self.port = self.sock.getsockname()[1]
        self.greet, self.read, self.received = greet, read, b""
        self.thread = threading.Thread(target=self.serve, daemon=True)
        self.thread.start()

    def serve(self):
        try:
            conn, _ = self.sock.accept()
        except OSError:
            return
        with conn:
            if self.greet:
                conn.sendall(self.greet)
            if not self.read:
                time.sleep(3)
                return
            conn.settimeout(10)
            while True:
                try:
                    chunk = conn.recv(65536)
                except OSError:
                    break
                if not chunk:
                    break
                self.received += chunk

    def close(self):
        self.sock.close()
        self.thread.join(timeout=5)


def state_packet():
    payload = b"\x00" * 20
    return (len(payload) + 5).to_bytes(4, "big") + b"\x10" + payload


def test_robot(run_tool, root):
    b = os.path.join(root, "tests/runtime/bundles/compressor/bundle.json")
    script = open(os.path.join(root, "tests/runtime/bundles/compressor/compressor.script"), "rb").read()
    fake = FakeController(greet=state_packet())
    p = run(run_tool, b, "--robot", f"ur://127.0.0.1:{fake.port}", timeout=30)
    fake.close()
    expect("--robot sends the URScript to the secondary interface and exits 0",
           p.returncode == 0 and fake.received == script and f"sent {len(script)} bytes" in p.stdout,
           (p.returncode, p.stdout, p.stderr, len(fake.received)))
    free = socket.socket()
    free.bind(("127.0.0.1", 0))
    port = free.getsockname()[1]
    free.close()
    start = time.monotonic()
    p = run(run_tool, b, "--robot", f"ur://127.0.0.1:{port}", timeout=30)
    expect("--robot: connection refused is exit 1 with a message", p.returncode == 1 and "cannot connect" in p.stdout + p.stderr
           and time.monotonic() - start < 5, p.stdout + p.stderr)
    silent = FakeController(read=False)
    start = time.monotonic()
    p = run(run_tool, b, "--robot", f"ur://127.0.0.1:{silent.port}", "--io-timeout", "0.5", timeout=30)
    elapsed = time.monotonic() - start
    silent.close()
    expect("--robot: an endpoint that sends no robot state times out (exit 1, --io-timeout)",
           p.returncode == 1 and "no robot state" in p.stdout + p.stderr and elapsed < 5, (elapsed, p.stdout, p.stderr))
    garbage = FakeController(greet=b"\xff\xff\xff\xff\x10", read=False)
    p = run(run_tool, b, "--robot", f"ur://127.0.0.1:{garbage.port}", "--io-timeout", "2", timeout=30)
    garbage.close()
    expect("--robot: an endpoint that is not a UR controller is exit 1", p.returncode == 1 and "does not speak" in p.stdout + p.stderr,
           p.stdout + p.stderr)
    # A connect timeout: a listener that never accepts, with its backlog already full.
    hold = socket.socket()
    hold.bind(("127.0.0.1", 0))
    hold.listen(0)
    fillers = []
    for _ in range(4):
        s = socket.socket()
        s.setblocking(False)
        try:
            s.connect(("127.0.0.1", hold.getsockname()[1]))
        except BlockingIOError:
            pass
        fillers.append(s)
    time.sleep(0.2)
    start = time.monotonic()
    p = run(run_tool, b, "--robot", f"ur://127.0.0.1:{hold.getsockname()[1]}", "--connect-timeout", "0.5",
            "--io-timeout", "0.5", timeout=30)
    elapsed = time.monotonic() - start
    for s in fillers:
        s.close()
    hold.close()
    expect("--robot: an unresponsive endpoint is exit 1 within the timeouts, never a hang",
           p.returncode == 1 and elapsed < 5 and ("timed out" in p.stdout + p.stderr or "no robot state" in p.stdout + p.stderr),
           (elapsed, p.stdout, p.stderr))


def test_compiled_warnings(tcc, run_tool, root, tmp):
    """A mesh warning is reported once, by tcc compile: tcc-run does not repeat it."""
    case = os.path.join(tmp, "mesh_open")
    shutil.copytree(os.path.join(root, "tests", "errors", "mesh_open"), case)
    out = os.path.join(case, "out")
    p = subprocess.run([tcc, "compile", "--color=never", "-o", out, "workflow.yaml"], cwd=case,
                       capture_output=True, text=True, env=dict(os.environ, NO_COLOR="1"))
    expect("an open mesh compiles with its warning (TCC0604)",
           p.returncode == 0 and p.stderr.count("[TCC0604]") == 1, p.stderr)
    p = run(run_tool, "--sim", "--auto", "--color=never", os.path.join(out, "bundle.json"))
    expect("tcc-run does not repeat the compiled mesh's warning",
           p.returncode == 0 and "TCC06" not in p.stderr and "warning" not in p.stderr, p.stderr)


def test_unattended_dialog(tcc, run_tool, root, tmp):
    """--auto gives a dialog its safe default: the airplane's screw that does not tighten in
    time (an injected timeout) asks continue / repeat / abort, and unattended the run aborts
    the screw task and fails, instead of taking the screw for fastened."""
    out = os.path.join(tmp, "airplane")
    p = subprocess.run([tcc, "compile", "--color=never", "-o", out, os.path.join(root, "examples/airplane/workflow.yaml")],
                       capture_output=True, text=True, env=dict(os.environ, NO_COLOR="1"))
    expect("the airplane compiles", p.returncode == 0, p.stderr)
    trace = os.path.join(tmp, "airplane_timeout.jsonl")
    p = run(run_tool, os.path.join(out, "bundle.json"), "--sim", "--auto", "--inject", "timeout@screw_a/fasten/drive",
            "--trace", trace)
    events = read_trace(trace) if os.path.exists(trace) else []
    dialogs = [e for e in events if e["ev"] == "dialog"]
    end = events[-1] if events else {}
    expect("--auto aborts the screw's timeout dialog (its default) and the run fails (exit 1)",
           p.returncode == 1 and len(dialogs) == 1 and dialogs[0].get("answer") == "abort"
           and dialogs[0].get("by") == "auto" and outcome_of(events, "screw_a/fasten/drive") == "timeout"
           and end.get("outcome") == "failure" and "screw_a/fasten" in end.get("reason", ""),
           p.stdout[-2000:] + p.stderr)
    # Nothing after the failed screw ran: the second screw was never picked.
    expect("no task runs after the aborted screw",
           not [e for e in events if e["ev"] == "task" and e.get("task", "").startswith("screw_b")],
           [e.get("task") for e in events if e["ev"] == "task"])
    answers = os.path.join(tmp, "repeat.yaml")
    with open(answers, "w") as f:
        f.write("dialogs: [repeat]\n")
    p = run(run_tool, os.path.join(out, "bundle.json"), "--sim", "--inject", "timeout@screw_a/fasten/drive",
            "--answers", answers, "--trace", trace)
    events = read_trace(trace) if os.path.exists(trace) else []
    drives = [e for e in events if e["ev"] == "enter" and e.get("path") == "screw_a/fasten/drive"]
    repeated = (events[-1] if events else {}).get("part_poses", {}).get("screw1")
    # Where the screw ends in a run without the fault.
    p0 = run(run_tool, os.path.join(out, "bundle.json"), "--sim", "--auto", "--trace", trace)
    events0 = read_trace(trace) if os.path.exists(trace) else []
    nominal = (events0[-1] if events0 else {}).get("part_poses", {}).get("screw1")
    same = repeated and nominal and max(abs(a - b) for a, b in zip(repeated[:3], nominal[:3])) < 1e-4
    expect("repeat drives the screw again, which then tightens: the run succeeds, screw1 where a run without the fault leaves it",
           p.returncode == 0 and p0.returncode == 0 and len(drives) == 2
           and outcome_of(events, "screw_a/fasten/drive") == "tightened" and same,
           (repeated, nominal, p.stdout[-2000:] + p.stderr))


def test_schema(tcc, bundles):
    out = subprocess.run([tcc, "schema", "bundle"], capture_output=True, check=True).stdout
    schema = json.loads(out)
    jsonschema.Draft7Validator.check_schema(schema)
    v = jsonschema.Draft7Validator(schema)
    bad = [b for b in bundles if list(v.iter_errors(json.load(open(b))))]
    expect(f"tcc schema bundle accepts the {len(bundles)} hand-written bundles", not bad, bad)
    broken = json.load(open(bundles[0]))
    broken["tasks"][0]["fsm"]["states"][0]["monitors"] = [{"event": "aborted", "kind": "timeout", "seconds": 1}]
    expect("the bundle schema rejects a reserved monitor event", list(v.iter_errors(broken)))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--tcc", required=True)
    ap.add_argument("--root", required=True)
    a = ap.parse_args()
    tcc = os.path.abspath(a.tcc)
    run_tool = os.path.join(os.path.dirname(tcc), "tcc-run")
    root = os.path.abspath(a.root)
    with tempfile.TemporaryDirectory() as tmp:
        bundles = test_bundles(run_tool, root, tmp)
        trace, stdout = test_compressor(run_tool, root, tmp)
        test_faults(run_tool, root, tmp)
        test_replay(run_tool, tmp, trace, stdout)
        test_teach(run_tool, root, tmp)
        test_usage(run_tool, root)
        test_robot(run_tool, root)
        test_compiled_warnings(tcc, run_tool, root, tmp)
        test_unattended_dialog(tcc, run_tool, root, tmp)
        test_schema(tcc, bundles)
    print(f"{len(FAILURES)} failure(s)" if FAILURES else "all runtime end-to-end checks pass")
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
