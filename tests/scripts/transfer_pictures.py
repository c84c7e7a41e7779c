"""The transfer paths as `tcc compile` draws them (spec/report.md): scene.glb holds one line
primitive per found path, its points the tool's positions from the move's start through the
state's via poses to its goal, as bundle.json has them; report.html lists every transfer state
and draws every found path. Used by compile_test.py (every example) and real_assemblies_test.py
(the IKEA table, whose transfers go around standing legs)."""

import html
import json
import math
import os
import re
import struct
import subprocess

HERE = os.path.dirname(os.path.abspath(__file__))


def glb_json(path):
    """The JSON chunk and the binary chunk of a .glb file."""
    with open(path, "rb") as f:
        data = f.read()
    magic, _, length = struct.unpack_from("<4sII", data, 0)
    assert magic == b"glTF" and length == len(data)
    n, kind = struct.unpack_from("<I4s", data, 12)
    assert kind == b"JSON"
    doc = json.loads(data[20:20 + n])
    binary = b""
    if 20 + n < len(data):
        m, kind = struct.unpack_from("<I4s", data, 20 + n)
        assert kind == b"BIN\0"
        binary = data[28 + n:28 + n + m]
    return doc, binary


def accessor_vec3(doc, binary, index):
    a = doc["accessors"][index]
    assert a["type"] == "VEC3" and a["componentType"] == 5126  # float
    view = doc["bufferViews"][a["bufferView"]]
    stride = view.get("byteStride", 12)
    start = view.get("byteOffset", 0) + a.get("byteOffset", 0)
    return [struct.unpack_from("<3f", binary, start + i * stride) for i in range(a["count"])], a


def glb_lines(path):
    """{node name: (mode, points, accessor)} for every node whose mesh draws lines."""
    doc, binary = glb_json(path)
    out = {}
    for node in doc.get("nodes", []):
        if "mesh" not in node:
            continue
        for prim in doc["meshes"][node["mesh"]]["primitives"]:
            if prim.get("mode", 4) in (1, 2, 3):
                points, acc = accessor_vec3(doc, binary, prim["attributes"]["POSITION"])
                out[node.get("name", "")] = (prim["mode"], points, acc, prim.get("material"), doc)
    return out


def moves_arm(bundle, task):
    """Whether tcc plans the task's moves: not when a human does it or the other arm (a `hand`
    other than 0, which holds its part where it is; spec/motion.md)."""
    humans = {a["name"] for a in bundle.get("agents", []) if a.get("kind") == "human"}
    if task.get("agent") in humans:
        return False
    for p in task.get("parameters", []):
        if p.get("name") == "hand" and p.get("value") not in (None, 0):
            return False
    return True


def transfer_states(bundle):
    """(task, state, via positions, goal position or None) of every transfer state the robot's
    moving arm makes, nested blocks included."""
    out = []

    def walk(task, fsm):
        for s in fsm.get("states", []):
            if s.get("transfer"):
                goal = s.get("config", {}).get("goal", {})
                pos = goal.get("value", {}).get("position") if goal.get("type") == "pose" and \
                    isinstance(goal.get("value"), dict) else None
                out.append((task, s["name"], [v["position"] for v in s.get("via", [])], pos))
            if s.get("fsm"):
                walk(task, s["fsm"])

    for t in bundle["tasks"]:
        if moves_arm(bundle, t):
            walk(t["name"], t["fsm"])
    return out


def report_rows(text):
    """The rows of report.html's Transfers table: dicts of its columns."""
    i = text.find('<h2 id="transfers">')
    if i < 0:
        return None
    j = text.find("</table>", i)
    rows = []
    for cells in re.findall(r"<tr>((?:<td>.*?</td>)+)</tr>", text[i:j if j >= 0 else len(text)]):
        c = [html.unescape(re.sub(r"<[^>]*>", "", x)) for x in re.findall(r"<td>(.*?)</td>", cells)]
        rows.append(dict(zip(("step", "task", "state", "carrying", "path", "via", "length",
                              "straight"), c)))
    return rows


def close(a, b, tol=1e-5):
    return all(abs(x - y) <= tol for x, y in zip(a, b)) and len(a) == len(b)


def check(out, expect, label, root=None):
    """Checks out/scene.glb and out/report.html against out/bundle.json. Returns the number
    of drawn paths that go around something (more than two points)."""
    with open(os.path.join(out, "bundle.json")) as f:
        bundle = json.load(f)
    states = transfer_states(bundle)
    lines = glb_lines(os.path.join(out, "scene.glb"))
    paths = {k: v for k, v in lines.items() if k.startswith("transfer ")}
    expect(f"{label}: every line in scene.glb is a transfer's path", set(paths) == set(lines), sorted(lines))
    names = {f"transfer {t}/{s}" for t, s, _, _ in states}
    expect(f"{label}: every path drawn is a transfer state of the bundle", set(paths) <= names,
           sorted(set(paths) - names))
    bad = []
    for task, state, via, goal in states:
        line = paths.get(f"transfer {task}/{state}")
        if line is None:
            continue
        mode, points, acc, _, _ = line
        lo = [min(p[k] for p in points) for k in range(3)]
        hi = [max(p[k] for p in points) for k in range(3)]
        ok = mode == 1 and len(points) == len(via) + 2 and close(acc["min"], lo, 0) and close(acc["max"], hi, 0)
        ok = ok and all(close(p, v) for p, v in zip(points[1:-1], via))
        ok = ok and (goal is None or close(points[-1], goal))
        if not ok:
            bad.append((task, state, len(points), len(via), points[:4], via[:2], goal))
    expect(f"{label}: each path in scene.glb runs from its start through the state's via poses to its goal "
           f"({len(paths)} lines)", not bad, bad[:3])
    carrying = {}
    with open(os.path.join(out, "report.html"), encoding="utf-8") as f:
        text = f.read()
    rows = report_rows(text)
    expect(f"{label}: report.html has the Transfers section", rows is not None)
    rows = rows or []
    expect(f"{label}: the report lists every transfer state ({len(rows)} rows)",
           sorted((r["task"], r["state"]) for r in rows) == sorted((t, s) for t, s, _, _ in states),
           (rows[:3], states[:3]))
    wrong = []
    for r in rows:
        name = f"transfer {r['task']}/{r['state']}"
        line = paths.get(name)
        carrying[name] = r["carrying"] != "—"
        if line is None:
            if not r["path"].startswith("not planned"):
                wrong.append(("no line", r))
            continue
        points = line[1]
        length = sum(math.dist(a, b) for a, b in zip(points, points[1:])) * 1000
        straight = math.dist(points[0], points[-1]) * 1000
        kind = "straight" if len(points) == 2 else "planned"
        if r["path"] != kind or int(r["via"]) != len(points) - 2 or \
                abs(float(r["length"]) - length) > 0.06 or abs(float(r["straight"]) - straight) > 0.06:
            wrong.append((r, kind, len(points), length, straight))
    expect(f"{label}: each report row says its path, via poses and lengths as scene.glb draws them",
           not wrong, wrong[:3])
    colours = {}
    for name, line in paths.items():
        colours.setdefault(carrying.get(name), set()).add(line[3])
    expect(f"{label}: carrying and empty-gripper paths have one material each, not shared",
           all(len(m) == 1 for m in colours.values()) and
           len(set().union(*colours.values()) if colours else set()) == len(colours), colours)
    svg = re.findall(r"<svg.*?</svg>", text[text.find('<h2 id="transfers">'):], re.S)
    polylines = len(re.findall(r"<polyline ", svg[0])) if svg else 0
    expect(f"{label}: the report draws each path in the top and the side view",
           polylines == 2 * len(paths), (polylines, len(paths)))
    if root:
        v = subprocess.run(["node", os.path.join(HERE, "validate_gltf.js"), os.path.join(root, ".tcc-tools"),
                            os.path.join(out, "scene.glb")], capture_output=True, text=True)
        expect(f"{label}: scene.glb with its paths passes the Khronos glTF validator without warnings",
               v.returncode == 0 and " 0 errors, 0 warnings" in v.stdout, v.stdout + v.stderr)
    return sum(1 for line in paths.values() if len(line[1]) > 2)
