#!/usr/bin/env python3
"""Writes the runner's hand-made test bundles (what `tcc compile` will write for similar
projects) and their meshes into tests/runtime/bundles/: peg_in_hole, compressor (seed 001:
two grasp_and_insert rotors and a grasp_and_place lid), screwing (seed 004: a nested screw
operation block with a user dialog and a taught screw pose) and recognize_pick (a recognised
pose in a flow parameter read by the next task). --check compares instead of writing.

Poses are the bundle's {"position", "quaternion": [x, y, z, w]}; the TCP points down (a
rotation of pi about x) for every grasp.
"""

import argparse
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from meshes import grid_box, stepped_cylinder  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "bundles")
DOWN = [1.0, 0.0, 0.0, 0.0]   # TCP z pointing down
FLIP_Y = [0.0, 1.0, 0.0, 0.0]  # a hole frame: z into the material
IDENT = [0.0, 0.0, 0.0, 1.0]


def r9(x):
    return round(x, 9) + 0.0


def pose(p, q=IDENT):
    return {"position": [r9(c) for c in p], "quaternion": q}


def const(kind, value, unit=None):
    v = {"type": kind, "value": value}
    if unit:
        v["unit"] = unit
    return v


def scalar(x, unit):
    return const("scalar", r9(x), unit)


def tcp(p):
    return const("pose", pose(p, DOWN))


def robot():
    return {"home": pose([0.0, 0.0, 0.5], DOWN), "tool_frame": pose([0.0, 0.0, 0.1]),
            "max_speed": 0.25, "max_acceleration": 1.2, "max_force": 150}


def controller():
    return {"profile": "sim", "implements": ["cylinder_insert", "gripper", "guarded_cartesian", "move_cartesian",
                                             "press", "recognize", "screw_in", "tool_change", "wait_user"],
            "commands": []}


def move(name, goal, speed=0.25, tolerance=None):
    cfg = {"goal": tcp(goal), "speed": scalar(speed, "m/s")}
    s = {"name": name, "kind": "skill", "skill": "move_cartesian", "config": cfg, "monitors": []}
    if tolerance:
        cfg["tolerance"] = scalar(tolerance, "m")
    return s


def tr(frm, on, to, calls=None):
    t = {"from": frm, "on": on, "to": to}
    if calls:
        t["calls"] = calls
    return t


def gripper(action):
    return [{"call": "gripper", "args": {"action": action}}]


def param(name, kind, unit, value, source, pset="secondary", **extra):
    p = {"name": name, "type": kind, "set": pset, "source": source}
    if unit:
        p["unit"] = unit
    if value is not None:
        p["value"] = value
    p.update(extra)
    return p


def grasp_and_insert(task, part_start, grasp_h, hole_top, length, force, dither, clearance_note):
    """Seed 001 Fig. 5: pregrasp, grasp, close, postgrasp, above the hole, pre-hole, guarded
    approach (ends on the force observer), cylinder_insert (ends on depth or on reaching the
    set-point at the bottom), open, retreat."""
    x, y, z = part_start
    hx, hy, hz = hole_top
    safe = 0.5
    grasp = [x, y, z + grasp_h]
    states = [
        move("pregrasp", [x, y, z + grasp_h + 0.05]),
        move("grasp", grasp, speed=0.05),
        move("postgrasp", [x, y, safe]),
        move("above_hole", [hx, hy, safe]),
        move("prehole", [hx, hy, hz + 0.02 + grasp_h], speed=0.1),
        {"name": "approach", "kind": "skill", "skill": "guarded_cartesian",
         "config": {"goal": tcp([hx, hy, hz - 0.01 + grasp_h]), "speed": scalar(0.01, "m/s"),
                    "force_threshold": scalar(10, "N"), "axis": const("vec3", [0, 0, 1])},
         "monitors": [{"event": "contact", "kind": "force_above", "threshold": 10, "axis": [0, 0, 1]},
                      {"event": "timeout", "kind": "timeout", "seconds": 5}]},
        {"name": "insert", "kind": "skill", "skill": "cylinder_insert",
         "config": {"task_frame": const("pose", pose([hx, hy, hz])),
                    "insertion_force": {"type": "scalar", "expr": "insertion_force", "unit": "N"},
                    "dither_amplitude": {"type": "scalar", "expr": "dither_amplitude", "unit": "N*m"},
                    "dither_frequency": scalar(2, "Hz"),
                    "insertion_length": scalar(length, "m"),
                    "damping": scalar(0.002, "s/kg"),
                    "timeout": scalar(20, "s"),
                    "max_force": scalar(80, "N")},
         # Inserted: pressing with (nearly) the set-point where the part is fully in (the part,
         # not the TCP: the fingers give a few millimetres under the push). A jam presses as
         # hard but higher up, and ends on the timeout.
         "monitors": [{"event": "inserted", "kind": "condition",
                       "expr": f"norm(force) > {round(0.9 * abs(force), 6)} N && "
                               f"norm(xyz({task['part']}.pose) - xyz({task['part']}.assembled)) < 1 mm"},
                      {"event": "timeout", "kind": "timeout", "seconds": 20}],
         "postconditions": [{"expr": f"norm(xyz({task['part']}.pose) - xyz({task['part']}.assembled)) < 1 mm",
                             "after": ["inserted"], "outcome": "misaligned"}]},
        move("retreat", [hx, hy, safe]),
        {"name": "done", "kind": "final", "outcome": "success"},
    ]
    transitions = [
        tr("pregrasp", "reached", "grasp"),
        tr("grasp", "reached", "postgrasp", gripper("close")),
        tr("postgrasp", "reached", "above_hole"),
        tr("above_hole", "reached", "prehole"),
        tr("prehole", "reached", "approach"),
        tr("approach", "contact", "insert"), tr("approach", "reached", "insert"),
        tr("insert", "inserted", "retreat", gripper("open")),
        tr("retreat", "reached", "done"),
    ]
    task["parameters"] = [
        param("insertion_force", "scalar", "N", force, "fuzzy:peg_in_hole rules 3,7", "secondary"),
        param("dither_amplitude", "scalar", "N*m", dither, "fuzzy:peg_in_hole rules 3,7", "secondary"),
        param("clearance", "scalar", "m", clearance_note, f"geometry:{task['name']}.clearance", "internal"),
    ]
    task["fsm"] = {"initial": "pregrasp", "states": states, "transitions": transitions}
    return task


def grasp_and_place(task, part_start, grasp_h, place_bottom):
    x, y, z = part_start
    px, py, pz = place_bottom
    safe = 0.5
    states = [
        move("pregrasp", [x, y, z + grasp_h + 0.05]),
        move("grasp", [x, y, z + grasp_h], speed=0.05),
        move("postgrasp", [x, y, safe]),
        move("above", [px, py, safe]),
        move("preplace", [px, py, pz + 0.05 + grasp_h], speed=0.1),
        {"name": "place", "kind": "skill", "skill": "guarded_cartesian",
         "config": {"goal": tcp([px, py, pz - 0.01 + grasp_h]), "speed": scalar(0.01, "m/s"),
                    "force_threshold": scalar(10, "N")},
         "monitors": [{"event": "contact", "kind": "force_above", "threshold": 10, "axis": [0, 0, 1]},
                      {"event": "timeout", "kind": "timeout", "seconds": 10}]},
        move("retreat", [px, py, safe]),
        {"name": "done", "kind": "final"},
    ]
    transitions = [
        tr("pregrasp", "reached", "grasp"),
        tr("grasp", "reached", "postgrasp", gripper("close")),
        tr("postgrasp", "reached", "above"),
        tr("above", "reached", "preplace"),
        tr("preplace", "reached", "place"),
        tr("place", "contact", "retreat", gripper("open")),
        tr("retreat", "reached", "done"),
    ]
    task["parameters"] = []
    task["fsm"] = {"initial": "pregrasp", "states": states, "transitions": transitions}
    return task


def sequence(tasks):
    nodes = [{"name": "start", "kind": "initial", "next": tasks[0]}]
    for i, t in enumerate(tasks):
        nodes.append({"name": t, "kind": "task", "task": t, "next": tasks[i + 1] if i + 1 < len(tasks) else "end"})
    nodes.append({"name": "end", "kind": "final", "outcome": "success"})
    return {"initial": "start", "nodes": nodes}


def bundle(name, parts, tasks, workflow, tools=None, flow=None):
    return {"bundle": 1, "name": name, "source_hash": "sha256:hand-written-test-bundle",
            "controller": controller(), "parts": parts, "tools": tools or [{"name": "gripper", "kind": "gripper"}],
            "agents": [{"name": "robot", "kind": "robot", "can": ["insert", "place", "screw", "recognize", "pick_and_place"]}],
            "flow": {"params": flow or []}, "workflow": workflow, "tasks": tasks, "robot": robot()}


def part(name, mesh, fixed, start, assembled, features, cylinders):
    return {"name": name, "mesh": f"meshes/{name}.stl" if mesh else None, "fixed": fixed,
            "start": pose(start), "assembled": pose(assembled),
            "features": {k: pose(p, q) for k, (p, q) in sorted(features.items())}, "cylinders": cylinders}


def cyl(feature, radius, z0, z1, hole=False, blind=False):
    c = {"feature": feature, "radius": r9(radius), "from": r9(z0), "to": r9(z1)}
    if hole:
        c["hole"] = True
        c["blind"] = blind
    return c


def pocket_grid(extent_x, extent_y, holes, margin):
    """Grid lines for a box with square pockets around round holes [(x, y, r)]."""
    xs = {-extent_x, extent_x}
    ys = {-extent_y, extent_y}
    for (x, y, r) in holes:
        h = r + margin
        xs |= {x - h, x + h}
        ys |= {y - h, y + h}
    xs, ys = sorted(xs), sorted(ys)
    cells = []
    for (x, y, r) in holes:
        h = r + margin
        cells.append((xs.index(x - h), xs.index(x + h), ys.index(y - h), ys.index(y + h)))
    return xs, ys, cells


def compressor():
    meshes = {}
    # Housing: 240 x 120 x 200 mm with two blind bores (seed 001 Table II clearances).
    bores = [(-0.06, 0.0, 0.03055), (0.06, 0.0, 0.03779)]
    xs, ys, cells = pocket_grid(0.12, 0.06, bores, 0.0025)
    meshes["housing"] = grid_box(xs, ys, 0.0, 0.2, [c + (0.008,) for c in cells])
    rotors = {"small_rotor": (0.0305, 0.01, -0.06), "big_rotor": (0.03775, 0.0125, 0.06)}
    for name, (r, stub, _) in rotors.items():
        meshes[name] = stepped_cylinder([(r, 0.0, 0.192), (stub, 0.192, 0.232)])
    lid_holes = [(-0.06, 0.0, 0.011), (0.06, 0.0, 0.0135)]
    xs, ys, cells = pocket_grid(0.12, 0.06, lid_holes, 0.002)
    meshes["housing_lid"] = grid_box(xs, ys, 0.0, 0.02, [c + (-1.0,) for c in cells])
    parts = [
        part("big_rotor", True, False, [0.06, 0.25, 0.0], [0.06, 0.0, 0.008],
             {"shaft": ([0, 0, 0], IDENT), "stub": ([0, 0, 0.192], IDENT), "grasp": ([0, 0, 0.217], IDENT)},
             [cyl("shaft", 0.03775, 0.0, 0.192), cyl("stub", 0.0125, 0.0, 0.04)]),
        part("housing", True, True, [0, 0, 0], [0, 0, 0],
             {"bore_small": ([-0.06, 0, 0.2], FLIP_Y), "bore_big": ([0.06, 0, 0.2], FLIP_Y), "top_face": ([0, 0, 0.2], IDENT)},
             [cyl("bore_small", 0.03055, 0.0, 0.192, True, True), cyl("bore_big", 0.03779, 0.0, 0.192, True, True)]),
        part("housing_lid", True, False, [0.0, -0.25, 0.0], [0.0, 0.0, 0.2],
             {"hole_small": ([-0.06, 0, 0.02], FLIP_Y), "hole_big": ([0.06, 0, 0.02], FLIP_Y), "grasp": ([0, 0, 0.02], IDENT)},
             [cyl("hole_small", 0.011, 0.0, 0.02, True), cyl("hole_big", 0.0135, 0.0, 0.02, True)]),
        part("small_rotor", True, False, [-0.06, 0.25, 0.0], [-0.06, 0.0, 0.008],
             {"shaft": ([0, 0, 0], IDENT), "stub": ([0, 0, 0.192], IDENT), "grasp": ([0, 0, 0.217], IDENT)},
             [cyl("shaft", 0.0305, 0.0, 0.192), cyl("stub", 0.01, 0.0, 0.04)]),
    ]
    tasks = [
        grasp_and_insert({"name": "insert_littlerotor", "type": "insert", "skill": "grasp_and_insert", "agent": "robot",
                          "part": "small_rotor", "target": "housing"},
                         [-0.06, 0.25, 0.0], 0.217, [-0.06, 0.0, 0.2], 0.192, -31.1, 1.13, 5e-05),
        grasp_and_insert({"name": "insert_bigrotor", "type": "insert", "skill": "grasp_and_insert", "agent": "robot",
                          "part": "big_rotor", "target": "housing"},
                         [0.06, 0.25, 0.0], 0.217, [0.06, 0.0, 0.2], 0.192, -33.5, 1.33, 4e-05),
        grasp_and_place({"name": "place_lid", "type": "place", "skill": "grasp_and_place", "agent": "robot",
                         "part": "housing_lid", "target": "housing"},
                        [0.0, -0.25, 0.0], 0.02, [0.0, 0.0, 0.2]),
    ]
    b = bundle("compressor", parts, tasks, sequence([t["name"] for t in tasks]))
    return b, meshes


def peg_in_hole():
    meshes = {}
    xs, ys, cells = pocket_grid(0.05, 0.05, [(0.0, 0.0, 0.01)], 0.002)
    meshes["plate"] = grid_box(xs, ys, 0.0, 0.04, [c + (0.01,) for c in cells])
    meshes["peg"] = stepped_cylinder([(0.00995, 0.0, 0.05)])
    parts = [
        part("peg", True, False, [0.15, 0.0, 0.0], [0.0, 0.0, 0.01],
             {"shaft": ([0, 0, 0], IDENT), "grasp": ([0, 0, 0.04], IDENT)}, [cyl("shaft", 0.00995, 0.0, 0.05)]),
        part("plate", True, True, [0, 0, 0], [0, 0, 0],
             {"hole": ([0, 0, 0.04], FLIP_Y)}, [cyl("hole", 0.01, 0.0, 0.03, True, True)]),
    ]
    task = grasp_and_insert({"name": "insert_peg", "type": "insert", "skill": "grasp_and_insert", "agent": "robot",
                             "part": "peg", "target": "plate"},
                            [0.15, 0.0, 0.0], 0.04, [0.0, 0.0, 0.04], 0.03, -25.0, 0.3, 5e-05)
    return bundle("peg_in_hole", parts, [task], sequence(["insert_peg"])), meshes


def screwing():
    """Seed 004's screwing skill: change to the screwdriver, pick the screw, then the "screw
    operation" block (outer observers) around move-to (the taught screw pose) and screw_in;
    a timeout of screw_in goes to a user dialog (continue / repeat / abort)."""
    meshes = {}
    hole = (0.4, 0.1, 0.00205)
    xs, ys, cells = pocket_grid(0.05, 0.05, [(0.0, 0.0, hole[2])], 0.0015)
    meshes["plate"] = grid_box(xs, ys, 0.0, 0.02, [c + (0.005,) for c in cells])
    meshes["screw"] = stepped_cylinder([(0.002, 0.0, 0.01), (0.0035, 0.01, 0.013)], n=16)
    parts = [
        part("plate", True, True, [0.4, 0.1, 0.0], [0.4, 0.1, 0.0], {"thread": ([0, 0, 0.02], FLIP_Y)},
             [cyl("thread", hole[2], 0.0, 0.015, True, True)]),
        # Seated with its tip on the pocket's floor (z = 5 mm), the head inside the counterbore.
        part("screw", True, False, [0.3, -0.1, 0.0], [0.4, 0.1, 0.005],
             {"shaft": ([0, 0, 0], IDENT), "grasp": ([0, 0, 0.013], IDENT)}, [cyl("shaft", 0.002, 0.0, 0.01)]),
    ]
    start, gh = [0.3, -0.1, 0.0], 0.013
    screw_pose_value = pose([0.4, 0.1, 0.0205 + gh], DOWN)
    inner = {
        "initial": "move_to",
        "states": [
            {"name": "move_to", "kind": "skill", "skill": "move_cartesian",
             "config": {"goal": {"type": "pose", "expr": "screw_pose"}, "speed": scalar(0.02, "m/s")}},
            {"name": "screw", "kind": "skill", "skill": "screw_in",
             "config": {"torque": {"type": "scalar", "expr": "torque", "unit": "N*m"},
                        "speed": {"type": "scalar", "expr": "speed", "unit": "rad/s"},
                        "task_frame": const("pose", pose([0.4, 0.1, 0.02])), "pitch": scalar(0.0007, "m")},
             "monitors": [{"event": "timeout", "kind": "timeout", "seconds": 30}]},
            {"name": "ask", "kind": "dialog", "dialog": "screwing timed out: continue, repeat or abort?"},
            {"name": "screwed", "kind": "final", "outcome": "success"},
        ],
        "transitions": [tr("move_to", "reached", "screw"), tr("screw", "tightened", "screwed"),
                        tr("screw", "timeout", "ask"), tr("ask", "repeat", "screw"), tr("ask", "continue", "screwed")],
    }
    states = [
        {"name": "change_tool", "kind": "skill", "skill": "tool_change", "config": {"tool": const("string", "screwdriver")}},
        move("pregrasp", [start[0], start[1], gh + 0.05]),
        move("grasp", [start[0], start[1], gh], speed=0.05),
        move("lift", [start[0], start[1], 0.2]),
        move("above_hole", [0.4, 0.1, 0.2]),
        {"name": "screw_operation", "kind": "block", "fsm": inner,
         "monitors": [{"event": "operation_timeout", "kind": "timeout", "seconds": 120}],
         "preconditions": [{"expr": "holding == \"screw\"", "outcome": "no_screw"}]},
        move("retreat", [0.4, 0.1, 0.2]),
        {"name": "done", "kind": "final"},
    ]
    transitions = [
        tr("change_tool", "done", "pregrasp"), tr("pregrasp", "reached", "grasp"),
        tr("grasp", "reached", "lift", gripper("close")), tr("lift", "reached", "above_hole"),
        tr("above_hole", "reached", "screw_operation"), tr("screw_operation", "success", "retreat", gripper("open")),
        tr("retreat", "reached", "done"),
    ]
    task = {"name": "screw_m4", "type": "screw", "skill": "screw", "agent": "robot", "part": "screw", "target": "plate",
            "parameters": [
                param("screw_pose", "pose", None, screw_pose_value, "teach", "primary", teach=True),
                param("torque", "scalar", "N*m", 2.5, "table:iso_metric_screws M4"),
                param("speed", "scalar", "rad/s", 6.283185307179586, "table:iso_metric_screws M4"),
            ],
            "fsm": {"initial": "change_tool", "states": states, "transitions": transitions}}
    tools = [{"name": "gripper", "kind": "gripper"}, {"name": "screwdriver", "kind": "screwdriver",
                                                      "station": pose([0.5, -0.3, 0.1])}]
    return bundle("screwing", parts, [task], sequence(["screw_m4"]), tools=tools), meshes


def recognize_pick():
    """A recognised pose written to a flow parameter, a decision on it, and a pick that reads
    it at run time (`along_z(pin_pose * ..., ...)`)."""
    meshes = {}
    xs, ys, cells = pocket_grid(0.04, 0.04, [(0.0, 0.0, 0.0105)], 0.002)
    meshes["tray"] = grid_box(xs, ys, 0.0, 0.03, [c + (0.01,) for c in cells])
    meshes["pin"] = stepped_cylinder([(0.01, 0.0, 0.04)])
    parts = [
        part("pin", True, False, [0.3, 0.2, 0.0], [0.0, 0.3, 0.01], {"shaft": ([0, 0, 0], IDENT), "grasp": ([0, 0, 0.03], IDENT)},
             [cyl("shaft", 0.01, 0.0, 0.04)]),
        part("tray", True, True, [0.0, 0.3, 0.0], [0.0, 0.3, 0.0], {"hole": ([0, 0, 0.03], FLIP_Y)},
             [cyl("hole", 0.0105, 0.0, 0.02, True, True)]),
    ]
    grasp_expr = "pin_pose * pose([0 m, 0 m, 30 mm], [180 deg, 0 deg, 0 deg])"
    recognize = {"name": "find_pin", "type": "recognize", "skill": "recognize", "agent": "robot", "part": "pin",
                 "parameters": [param("result", "pose", None, None, "explicit", "internal", binding="pin_pose")],
                 "fsm": {"initial": "look", "states": [
                     {"name": "look", "kind": "skill", "skill": "recognize",
                      "config": {"part": const("string", "pin"), "noise": scalar(0.0002, "m")},
                      "postconditions": [{"expr": "norm(xyz(result) - xyz(pin.pose)) < 2 mm", "after": ["found"]}]},
                     {"name": "done", "kind": "final"}],
                     "transitions": [tr("look", "found", "done")]}}
    safe = 0.3
    pick = {"name": "place_pin", "type": "pick_and_place", "skill": "pick_and_place", "agent": "robot", "part": "pin",
            "target": "tray",
            "parameters": [param("pin_pose", "pose", None, None, "flow:pin_pose", "primary", binding="pin_pose"),
                           param("grasp_pose", "pose", None, None, "explicit", "internal", expr=grasp_expr)],
            "fsm": {"initial": "pregrasp", "states": [
                {"name": "pregrasp", "kind": "skill", "skill": "move_cartesian",
                 "config": {"goal": {"type": "pose", "expr": "along_z(grasp_pose, -50 mm)"}}},
                {"name": "grasp", "kind": "skill", "skill": "move_cartesian",
                 "config": {"goal": {"type": "pose", "expr": "grasp_pose"}, "speed": scalar(0.05, "m/s")}},
                {"name": "lift", "kind": "skill", "skill": "move_cartesian",
                 "config": {"goal": {"type": "pose", "expr": "pose(xyz(grasp_pose) + [0 m, 0 m, 0.2 m], rot(grasp_pose))"}}},
                move("above", [0.0, 0.3, safe]),
                move("preplace", [0.0, 0.3, 0.03 + 0.01 + 0.03]),
                {"name": "place", "kind": "skill", "skill": "guarded_cartesian",
                 "config": {"goal": tcp([0.0, 0.3, 0.03 - 0.03 + 0.03]), "speed": scalar(0.01, "m/s"),
                            "force_threshold": scalar(8, "N")},
                 "monitors": [{"event": "timeout", "kind": "timeout", "seconds": 10}]},
                move("retreat", [0.0, 0.3, safe]),
                {"name": "done", "kind": "final"}],
                "transitions": [tr("pregrasp", "reached", "grasp"), tr("grasp", "reached", "lift", gripper("close")),
                                tr("lift", "reached", "above"), tr("above", "reached", "preplace"),
                                tr("preplace", "reached", "place"), tr("place", "contact", "retreat", gripper("open")),
                                tr("place", "reached", "retreat", gripper("open")), tr("retreat", "reached", "done")]}}
    flow = [{"name": "pin_pose", "type": "pose", "source": "flow", "set": "primary"}]
    workflow = {"initial": "start", "nodes": [
        {"name": "start", "kind": "initial", "next": "find_pin"},
        {"name": "find_pin", "kind": "task", "task": "find_pin", "next": "reachable"},
        {"name": "reachable", "kind": "decision", "condition": "norm(xyz(pin_pose)) < 1 m", "then": "place_pin",
         "else": "unreachable"},
        {"name": "place_pin", "kind": "task", "task": "place_pin", "next": "end"},
        {"name": "unreachable", "kind": "final", "outcome": "unreachable"},
        {"name": "end", "kind": "final", "outcome": "success"}]}
    return bundle("recognize_pick", parts, [recognize, pick], workflow, flow=flow), meshes


SCRIPT = """# {name}.script: a stand-in for the URScript `tcc compile` writes (test bundle).
def {name}():
  textmsg("tcc: {name}")
  movej(p[0.0, 0.0, 0.5, 3.14159265358979, 0.0, 0.0], a=1.2, v=0.25)
end
{name}()
"""


def render():
    files = {}
    for make in (compressor, peg_in_hole, screwing, recognize_pick):
        b, meshes = make()
        name = b["name"]
        files[f"{name}/bundle.json"] = (json.dumps(b, indent=1, sort_keys=True) + "\n").encode()
        files[f"{name}/{name}.script"] = SCRIPT.format(name=name).encode()
        for part_name, mesh in sorted(meshes.items()):
            files[f"{name}/meshes/{part_name}.stl"] = mesh.stl(f"tcc test mesh {part_name} (metres)")
    return files


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--check", action="store_true", help="compare with the files on disk instead of writing")
    ap.add_argument("--out", default=OUT)
    args = ap.parse_args()
    bad = 0
    for rel, data in sorted(render().items()):
        path = os.path.join(args.out, rel)
        if args.check:
            try:
                with open(path, "rb") as f:
                    same = f.read() == data
            except OSError:
                same = False
            if not same:
                print(f"differs: {rel} (run tests/runtime/make_bundles.py)")
                bad += 1
            continue
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "wb") as f:
            f.write(data)
    if args.check:
        print("bundles up to date" if not bad else f"{bad} file(s) differ")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
