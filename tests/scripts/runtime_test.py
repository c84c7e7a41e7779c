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
import signal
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
        # Aligned with its bore, the rotor reaches the hole's mouth without a force.
        expect(f"compressor: {task}'s guarded approach reaches the mouth of the bore",
               len(fired) == 1 and outcome_of(events, f"{task}/approach") == "reached", fired)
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


def released_bundle(root, tmp):
    """The compressor with the small rotor's release in the insertion's exit handler (not in the
    transition out of it): however the insertion ends, the gripper lets go."""
    folder = os.path.join(tmp, "released")
    shutil.copytree(os.path.join(root, "tests/runtime/bundles/compressor"), folder)
    path = os.path.join(folder, "bundle.json")
    b = json.load(open(path))
    task = next(t for t in b["tasks"] if t["name"] == "insert_littlerotor")
    insert = next(s for s in task["fsm"]["states"] if s["name"] == "insert")
    insert["exit"] = [{"call": "gripper", "args": {"action": "open"}}]
    for t in task["fsm"]["transitions"]:
        if t["from"] == "insert":
            t.pop("calls", None)
    with open(path, "w") as f:
        json.dump(b, f, indent=1, sort_keys=True)
    return path


def test_exit_calls(run_tool, root, tmp):
    """Aborts and faults run the exit calls to their end (not skipped as interrupted); a failing
    exit call ends the run on aborted."""
    b = released_bundle(root, tmp)
    insert = "insert_littlerotor/insert"
    trace = os.path.join(tmp, "released.jsonl")
    p = run(run_tool, b, "--sim", "--auto", "--trace", trace)
    events = read_trace(trace)
    exit_calls = [e for e in events if e["ev"] == "call" and e.get("exit_handler")]
    expect("exit calls: a run with an exit call succeeds, the call done",
           p.returncode == 0 and [e["result"] for e in exit_calls] == ["done"] and events[-1]["outcome"] == "success",
           p.stdout[-800:] + p.stderr)
    entered = next(e["t"] for e in events if e["ev"] == "enter" and e["path"] == insert)
    answers = os.path.join(tmp, "pause_abort.yaml")
    with open(answers, "w") as f:
        f.write(f"pauses: [{{at: {entered + 1:.3f} s}}]\nsteps: [abort]\n")
    cases = [("an abort from a pause", ["--answers", answers], "aborted by the user while paused"),
             ("--max-time", ["--auto", "--max-time", f"{entered + 1:.3f}"], "--max-time"),
             ("an injected user abort", ["--auto", "--inject", f"user_abort@{insert}+1"], "user abort")]
    for name, args, reason in cases:
        trace = os.path.join(tmp, "released_abort.jsonl")
        p = run(run_tool, b, "--sim", "--trace", trace, *args)
        events = read_trace(trace)
        end = events[-1]
        calls = [e for e in events if e["ev"] == "call" and e.get("exit_handler") and e["path"] == insert]
        handler = [e["t"] for e in events if e["ev"] == "exit_handler" and e["path"] == insert]
        expect(f"exit calls: {name} runs the exit call gripper open to its end (exit 1)",
               p.returncode == 1 and len(calls) == 1 and calls[0]["result"] == "done" and handler
               and calls[0]["t"] - handler[0] >= 0.249 and outcome_of(events, insert) == "aborted",
               (calls, p.stdout[-600:], p.stderr))
        expect(f"exit calls: after {name} the end shows the gripper open, nothing held, at rest",
               end["ev"] == "end" and end["outcome"] == "aborted" and reason in end.get("reason", "")
               and end["robot"]["gripper"] == "open" and end["robot"]["holding"] == ""
               and end["robot"]["moving"] is False and end["robot"]["force_mode"] is False, end)
    trace = os.path.join(tmp, "released_fail.jsonl")
    p = run(run_tool, b, "--sim", "--auto", "--trace", trace, "--inject", f"gripper_fail@{insert}")
    events = read_trace(trace)
    end = events[-1]
    errors = [e for e in events if e["ev"] == "error" and e.get("path") == insert]
    observed = [e["event"] for e in events if e["ev"] == "observer" and e.get("path") == insert]
    expect("exit calls: a failing exit call (gripper_fail) ends the run on aborted, exit 1, though the insertion worked",
           p.returncode == 1 and observed == ["inserted"] and outcome_of(events, insert) == "aborted"
           and end["outcome"] == "aborted" and "exit call gripper action=open" in end.get("reason", "")
           and len(errors) == 1 and end["robot"]["holding"] == "small_rotor",
           (observed, errors, end, p.stderr))


def interrupted_run(run_tool, bundle, trace, sig, after):
    """Starts tcc-run --realtime, sends \p sig after \p after s; (exit code, events, s waited)."""
    env = dict(os.environ, NO_COLOR="1", LC_ALL="C")
    start = time.monotonic()
    proc = subprocess.Popen([run_tool, bundle, "--sim", "--auto", "--realtime", "--trace", trace],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, stdin=subprocess.DEVNULL, env=env, text=True)
    # The handlers are installed before the run's first event: wait for it, then a while more.
    while time.monotonic() - start < 30 and proc.poll() is None and not (os.path.exists(trace) and os.path.getsize(trace)):
        time.sleep(0.01)
    time.sleep(after)
    proc.send_signal(sig)
    try:
        out, err = proc.communicate(timeout=60)
    except subprocess.TimeoutExpired:
        proc.kill()
        out, err = proc.communicate()
    return proc.returncode, read_trace(trace) if os.path.exists(trace) else [], time.monotonic() - start, out + err


def test_interrupts(tcc, run_tool, root, tmp):
    """SIGINT and SIGTERM abort in order: exit handlers, the end event, exit 130 / 143."""
    out = os.path.join(tmp, "compressor_example")
    p = subprocess.run([tcc, "compile", "--color=never", "-o", out, os.path.join(root, "examples/compressor/workflow.yaml")],
                       capture_output=True, text=True)
    expect("interrupts: examples/compressor compiles", p.returncode == 0, p.stderr)
    for sig, code, bundle in ((signal.SIGINT, 130, out),
                              (signal.SIGTERM, 143, os.path.join(root, "tests/runtime/bundles/compressor/bundle.json"))):
        name = signal.Signals(sig).name
        trace = os.path.join(tmp, f"interrupt_{name}.jsonl")
        rc, events, waited, text = interrupted_run(run_tool, bundle, trace, sig, 1.0)
        end = events[-1] if events else {}
        expect(f"interrupts: {name} ends tcc-run --realtime with exit {code} and an end event",
               rc == code and end.get("ev") == "end" and end.get("outcome") == "aborted"
               and f"interrupted by {name}" in end.get("reason", ""), (rc, end, text[-600:]))
        # Every level the signal aborted ran its exit handler after the signal, before its exit.
        aborted = [i for i, e in enumerate(events) if e["ev"] == "exit" and name in e.get("reason", "")]
        handled = all(any(events[j]["ev"] == "exit_handler" and events[j]["path"] == events[i]["path"]
                          for j in range(i - 1, -1, -1) if events[j]["ev"] not in ("sample", "call"))
                      for i in aborted)
        balanced, why = exits_balanced(events)
        task_handler = any(e["ev"] == "exit_handler" and "/" not in e["path"] for e in events[aborted[0]:]) if aborted else False
        expect(f"interrupts: after {name} every running level ran its exit handler, innermost first",
               aborted and handled and balanced and task_handler and end["robot"]["moving"] is False
               and end["robot"]["force_mode"] is False, (why, [e for e in events if e["ev"] != "sample"][-8:]))
        # Paced: the simulation did not run ahead of the wall clock.
        expect(f"interrupts: with --realtime the run was interrupted at a simulated time within the wall time",
               end and end["t"] < waited + 1.0, (end.get("t"), waited))


def test_realtime(run_tool, root):
    b = os.path.join(root, "tests/runtime/bundles/rules/sequence.json")
    timings = {}
    for name, args in (("plain", []), ("realtime", ["--realtime"]), ("speed 4", ["--realtime", "--speed", "4"])):
        start = time.monotonic()
        p = run(run_tool, b, "--sim", "--auto", "-q", *args)
        timings[name] = (time.monotonic() - start, p)
    sim = 1.959  # the bundle's simulated run time
    plain, realtime, fast = timings["plain"], timings["realtime"], timings["speed 4"]
    expect("--realtime: the run takes at least its simulated time on the wall clock",
           realtime[1].returncode == 0 and realtime[0] >= 0.8 * sim and f"{sim:.3f}" in realtime[1].stdout,
           (realtime[0], realtime[1].stdout))
    expect("--realtime --speed 4: at least a quarter of it", fast[1].returncode == 0 and fast[0] >= 0.8 * sim / 4, fast[0])
    expect("without --realtime the simulation runs faster than the wall clock",
           plain[1].returncode == 0 and plain[0] < sim and f"{sim:.3f}" in plain[1].stdout, (plain[0], plain[1].stdout))
    for name, args in (("--speed without --realtime", ["--sim", "--speed", "2"]),
                       ("--speed 0", ["--sim", "--realtime", "--speed", "0"]),
                       ("--realtime with --robot", ["--robot", "ur://127.0.0.1:1", "--realtime"])):
        p = run(run_tool, b, *args)
        expect(f"usage: {name} exits 2", p.returncode == 2, p.stdout[-300:] + p.stderr)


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
           p.returncode == 0 and all(s in p.stdout for s in ("--sim", "--robot", "sensor_dropout", "--answers", "Exit codes", "No robot",
                                                             "--realtime", "SIGINT", "130")),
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
    time (an injected timeout 1 ms into the drive: the screw, fallen into its hole, seats in
    2 ms) asks continue / repeat / abort, and unattended the run aborts
    the screw task and fails, instead of taking the screw for fastened."""
    out = os.path.join(tmp, "airplane")
    p = subprocess.run([tcc, "compile", "--color=never", "-o", out, os.path.join(root, "examples/airplane/workflow.yaml")],
                       capture_output=True, text=True, env=dict(os.environ, NO_COLOR="1"))
    expect("the airplane compiles", p.returncode == 0, p.stderr)
    trace = os.path.join(tmp, "airplane_timeout.jsonl")
    p = run(run_tool, os.path.join(out, "bundle.json"), "--sim", "--auto", "--inject", "timeout@screw_a/fasten/drive+0.001",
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
    p = run(run_tool, os.path.join(out, "bundle.json"), "--sim", "--inject", "timeout@screw_a/fasten/drive+0.001",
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
        test_exit_calls(run_tool, root, tmp)
        test_interrupts(tcc, run_tool, root, tmp)
        test_realtime(run_tool, root)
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
