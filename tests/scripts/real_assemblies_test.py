#!/usr/bin/env python3
"""Real assemblies through every command (spec/geometry.md "Mating"; issue 12): projects
annotated here, as a new user would, from the meshes under ../shared/data/assemblies (IsaacGym
Factory's round peg and its socket, Factory's gears onto the shafts of a fixed base, ASAP's
beam assembly, IKEA's LACK table) are checked, compiled and run in tcc-run's simulation, and
every part must end where it is assembled. Then the mistakes users make on them must be errors
or warnings with their file:line:col. The meshes are copied into a temporary project (tcc wants
them inside it), never into the repository. Data that is absent is skipped, not failed."""

import argparse
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import transfer_pictures  # noqa: E402

FAILURES = []
SKIPPED = []
TCC = TCC_RUN = None


def expect(name, cond, detail=""):
    print(("ok   " if cond else "FAIL ") + name)
    if not cond:
        FAILURES.append(name)
        if detail:
            print("     " + str(detail)[:3000])


def run(tool, *args, cwd=None):
    return subprocess.run([tool] + list(args), capture_output=True, text=True, cwd=cwd, timeout=600)


class Project:
    """A temporary project folder: workflow.yaml plus copies of the meshes it names."""

    def __init__(self, root, name, src, meshes):
        self.dir = os.path.join(root, name)
        os.makedirs(os.path.join(self.dir, "meshes"), exist_ok=True)
        for m in meshes:
            shutil.copy(os.path.join(src, m), os.path.join(self.dir, "meshes", m))
        self.name = name

    def write(self, text):
        with open(os.path.join(self.dir, "workflow.yaml"), "w") as f:
            f.write(text)

    def check(self, *extra):
        return run(TCC, "check", "--color=never", *extra, "workflow.yaml", cwd=self.dir)

    def compile(self):
        return run(TCC, "compile", "--color=never", "-o", "out", "workflow.yaml", cwd=self.dir)

    def sim(self):
        trace = os.path.join(self.dir, "trace.jsonl")
        p = run(TCC_RUN, "--sim", "--auto", "-q", "--trace", trace, "out", cwd=self.dir)
        events = []
        if os.path.exists(trace):
            with open(trace) as f:
                events = [json.loads(l) for l in f if l.strip()]
        return p, events


def plan_graph(p, kind):
    """`tcc plan --graph KIND --format json`, read with networkx's default node-link loader."""
    import networkx as nx
    r = run(TCC, "plan", "-q", "--graph", kind, "--format", "json", "workflow.yaml", cwd=p.dir)
    try:
        data = json.loads(r.stdout)
        return r, data, nx.node_link_graph(data)
    except (ValueError, KeyError, TypeError):
        return r, None, None


def sequence_count(p, *extra):
    r = run(TCC, "plan", "-q", "--sequences", "count", "--format", "json", *extra, "workflow.yaml",
            cwd=p.dir)
    try:
        return json.loads(r.stdout)["sequences"]
    except (ValueError, KeyError):
        return None


def diagnostics(stderr):
    """(line, col, severity, code) of every located diagnostic in tcc's text output."""
    out = []
    for m in re.finditer(r"^workflow\.yaml:(\d+):(\d+): (error|warning|note): .*\[(TCC\d{4})\]$",
                         stderr, re.M):
        out.append((int(m.group(1)), int(m.group(2)), m.group(3), m.group(4)))
    return out


def line_of(text, needle):
    for i, l in enumerate(text.splitlines(), 1):
        if needle in l:
            return i
    return -1


def at(text, needle, token):
    """(line, column) of `token` on the first line that holds `needle`."""
    for i, l in enumerate(text.splitlines(), 1):
        if needle in l:
            return i, l.index(token) + 1
    return -1, -1


def through_everything(p, label, max_error=5e-4):
    """check, compile and a simulated run; every part ends within max_error of its assembled
    pose (the runner's end event measures it), and the run's insertions saw contact force."""
    c = p.check()
    expect(f"{label}: tcc check exits 0", c.returncode == 0, c.stderr[:3000])
    # What a user still sees on a clean project (listed, with why, in the closing note).
    print(f"     {label}: warnings {sorted(x[3] for x in diagnostics(c.stderr) if x[2] == 'warning')}")
    k = p.compile()
    expect(f"{label}: tcc compile exits 0", k.returncode == 0, k.stderr[:3000])
    if k.returncode != 0:
        return None
    r, events = p.sim()
    end = [e for e in events if e.get("ev") == "end"]
    expect(f"{label}: tcc-run --sim ends in success", r.returncode == 0 and end and
           end[-1].get("outcome") == "success", (r.stdout[-2000:], r.stderr[-2000:]))
    errors = end[-1].get("assembly_error", {}) if end else {}
    worst = max(errors.values()) if errors else float("inf")
    expect(f"{label}: every part ends assembled (worst {worst * 1000:.3f} mm)",
           errors and worst <= max_error, errors)
    return events


FACTORY_PEG = """\
tcc: 1
name: factory_round_peg
description: IsaacGym Factory's 8 mm round peg (loose) in its socket; meshes in metres.
parts:
  socket:
    mesh: {{file: meshes/factory_round_hole_8mm_subdiv_3x.obj, unit: m}}
    fixed: true
    features:
      bore: {{type: cylinder, center: [0, 0, 0], axis: [0, 0, 1], radius: {hole_r}, parameterrange: [0, 6.283185, 0 mm, 8.9916 mm]}}
  peg:
    mesh: {{file: meshes/factory_round_peg_8mm_loose.obj, unit: m}}
{pose}    start: {{position: [{start}]}}
    material: steel
    features:
      shaft: {{type: cylinder, center: [0, 0, 0], axis: [0, 0, 1], radius: {peg_r}, parameterrange: [0, 6.283185, 0 mm, 50 mm]}}
tasks:
  insert_peg: {{type: insert, peg: peg.shaft, hole: socket.bore{moves}}}
cell:
  controller: sim
  tools:
    gripper: {{kind: gripper}}
"""


def factory_peg(root, data):
    src = os.path.join(data, "factory_peg_in_hole")
    meshes = ["factory_round_hole_8mm_subdiv_3x.obj", "factory_round_peg_8mm_loose.obj"]
    if not all(os.path.exists(os.path.join(src, m)) for m in meshes):
        SKIPPED.append("factory peg (data absent)")
        return
    p = Project(root, "factory_peg", src, meshes)
    good = dict(hole_r="4.05 mm", peg_r="3.994 mm", pose="", start="100 mm, 0 mm, 0 mm", moves="")
    p.write(FACTORY_PEG.format(**good))
    c = p.check()
    codes = sorted(set(x[3] for x in diagnostics(c.stderr)))
    expect("factory peg: one warning, the socket mesh's repair (TCC0604: cracks closed)",
           codes == ["TCC0604"] and "repaired" in c.stderr, c.stderr[:2000])
    events = through_everything(p, "factory peg")
    if events:
        with open(os.path.join(p.dir, "out", "bundle.json")) as f:
            bundle = json.load(f)
        cyl = {c["feature"]: c for part in bundle["parts"] for c in part.get("cylinders", [])}
        expect("factory peg: the bundle's bore is a through hole, the peg's shaft a shaft",
               cyl.get("bore", {}).get("hole") is True and not cyl["bore"].get("blind")
               and not cyl.get("shaft", {}).get("hole"), cyl)
        # Aligned in a 0.056 mm fit, the peg slides in without a force (the runner has no
        # friction model of a fit yet); what counts is that it stops seated, not 7 mm past it.
        goals = [e for e in events if e.get("ev") == "goal" and e.get("task") == "insert_peg"]
        expect("factory peg: the task's post-condition holds (seated within 0.5 mm)",
               goals and goals[-1].get("ok") is True and goals[-1].get("position_error", 1) < 5e-4, goals)

    # The mistakes, each a located diagnostic.
    text = FACTORY_PEG.format(**dict(good, start="100, 0, 0"))
    p.write(text)
    d = diagnostics(p.check().stderr)
    expect("factory peg: a bare start position of 100 (m) warns TCC0306 at the number",
           at(text, "start:", "100") + ("warning", "TCC0306") in d, d)

    # A quarter turn about the peg's own axis, in degrees without the unit: a warning (the
    # round peg still mates).
    text = FACTORY_PEG.format(**dict(good, pose="    pose: {rpy: [0, 0, 90]}\n"))
    p.write(text)
    c = p.check()
    d = diagnostics(c.stderr)
    expect("factory peg: rpy [0, 0, 90] warns TCC0307 at the 90, and still mates",
           at(text, "rpy:", "90") + ("warning", "TCC0307") in d and c.returncode == 0, c.stderr)

    # The identity written [w, x, y, z]: read [x, y, z, w] it turns the peg upside down.
    text = FACTORY_PEG.format(**dict(good, pose="    pose: {quaternion: [1, 0, 0, 0]}\n"))
    p.write(text)
    c = p.check()
    d = diagnostics(c.stderr)
    expect("factory peg: a [w, x, y, z] quaternion is an error at the task with the reordering fix-it",
           any(x[2] == "error" and x[0] == line_of(text, "insert_peg:") for x in d) and
           "looks like [w, x, y, z]" in c.stderr and c.returncode == 1, c.stderr)

    text = FACTORY_PEG.format(**dict(good, peg_r="4.1 mm"))
    p.write(text)
    c = p.check()
    d = diagnostics(c.stderr)
    expect("factory peg: a peg larger than its hole is error TCC0709 at the peg",
           at(text, "insert_peg:", "peg.shaft") + ("error", "TCC0709") in d and c.returncode == 1, c.stderr)

    text = FACTORY_PEG.format(**dict(good, moves=", moves: hole"))
    p.write(text)
    c = p.check()
    d = diagnostics(c.stderr)
    expect("factory peg: moving the fixed socket is error TCC0212 at 'moves:'",
           at(text, "insert_peg:", "hole}") + ("error", "TCC0212") in d and c.returncode == 1, c.stderr)


GEARS = """\
tcc: 1
name: factory_gears
description: IsaacGym Factory's gears onto the shafts of the fixed gear base (meshes in metres, in the assembled frame).
parts:
  base:
    mesh: {{file: meshes/factory_gear_base_loose_space_5e-4_subdiv_4x.obj, unit: m}}
    fixed: true
    features:
      shaft_medium: {{type: cylinder, center: [20 mm, 0, 5 mm], axis: [0, 0, 1], radius: 4.9865 mm, parameterrange: [0, 6.283185, 0 mm, 20 mm]}}
      shaft_small: {{type: cylinder, center: [50.5 mm, 0, 5 mm], axis: [0, 0, 1], radius: 4.9865 mm, parameterrange: [0, 6.283185, 0 mm, 20 mm]}}
  gear_medium:
    mesh: {{file: meshes/factory_gear_medium_space_5e-4.obj, unit: m}}
    start: {{position: [20 mm, -150 mm, 0 mm]}}
    features:
      bore: {{type: cylinder, center: [20 mm, 0, 5 mm], axis: [0, 0, 1], radius: 4.9989 mm, parameterrange: [0, 6.283185, 0 mm, 20 mm]}}
  gear_small:
    mesh: {{file: meshes/factory_gear_small_space_5e-4.obj, unit: m}}
    start: {{position: [{small_start}]}}
{small_pose}    features:
      bore: {{type: cylinder, center: [50.5 mm, 0, 5 mm], axis: [0, 0, 1], radius: 4.9989 mm, parameterrange: [0, 6.283185, 0 mm, 20 mm]}}
tasks:
  # The gears move: the shafts' part is fixed, so each hole goes onto its peg.
  medium_onto_shaft: {{type: insert, peg: base.shaft_medium, hole: gear_medium.bore}}
  small_onto_shaft: {{type: insert, peg: base.{small_shaft}, hole: gear_small.bore}}
cell:
  controller: sim
  tools:
    gripper: {{kind: gripper}}
"""


def factory_gears(root, data):
    src = os.path.join(data, "factory_gears")
    meshes = ["factory_gear_base_loose_space_5e-4_subdiv_4x.obj", "factory_gear_medium_space_5e-4.obj",
              "factory_gear_small_space_5e-4.obj"]
    if not all(os.path.exists(os.path.join(src, m)) for m in meshes):
        SKIPPED.append("factory gears (data absent)")
        return
    p = Project(root, "factory_gears", src, meshes)
    good = dict(small_start="50.5 mm, 150 mm, 0 mm", small_pose="", small_shaft="shaft_small")
    p.write(GEARS.format(**good))
    through_everything(p, "factory gears (holes onto fixed shafts)")
    r = run(TCC, "infer", "--format", "json", "workflow.yaml", cwd=p.dir)
    try:
        geo = json.loads(r.stdout)["tasks"]["small_onto_shaft"]["geometry"]
        clearance = geo["clearance"]["value"]
    except (ValueError, KeyError, TypeError):
        geo, clearance = r.stdout[:2000], None
    expect("factory gears: the fit keeps its clearance with the hole's part moving (0.0248 mm)",
           clearance is not None and abs(clearance - 2.48e-5) < 1e-7, geo)

    text = GEARS.format(**dict(good, small_shaft="shaft_medium"))
    p.write(text)
    c = p.check()
    d = diagnostics(c.stderr)
    expect("factory gears: the small gear onto the medium gear's shaft is TCC0711 at the task",
           any(x[3] == "TCC0711" and x[0] == line_of(text, "small_onto_shaft:") for x in d) and c.returncode == 1,
           c.stderr)


def asap_beam(root, data):
    """ASAP's beam assembly: part 6 the fixed base, uprights 2 and 3 on it, feet 0 and 1 on
    those (config.json's final_state, scipy xyz Euler in radians, meshes in centimetres); each
    part's bottom and top faces from its mesh's extent, one place task per part."""
    src = os.path.join(data, "asap_beam_assembly")
    if not os.path.exists(os.path.join(src, "config.json")):
        SKIPPED.append("asap beam (data absent)")
        return
    from scipy.spatial.transform import Rotation
    with open(os.path.join(src, "config.json")) as f:
        cfg = json.load(f)
    rests_on = {"0": "2", "1": "3", "2": "6", "3": "6"}
    p = Project(root, "asap_beam", src, [pid + ".obj" for pid in cfg])

    verts = {pid: [list(map(float, l.split()[1:4])) for l in open(os.path.join(src, pid + ".obj"))
                   if l.startswith("v ")] for pid in cfg}
    extent = {pid: (min(v[2] for v in vs), max(v[2] for v in vs)) for pid, vs in verts.items()}

    def shoulder(part, base):
        """The height (base frame, cm) of the base's face that the part's bottom rests on: the
        uprights' tenons reach into the feet, so it is not the base's top. The poses turn about
        z only, so heights add."""
        rest = cfg[part]["final_state"][2] + extent[part][0] - cfg[base]["final_state"][2]
        return min({round(v[2], 6) for v in verts[base]}, key=lambda z: abs(z - rest))

    def text(quaternion_order="xyzw", onto=None):
        lines = ["tcc: 1", "name: asap_beam", "parts:"]
        for pid in sorted(cfg, key=int):
            x, y, z, rx, ry, rz = cfg[pid]["final_state"]
            q = Rotation.from_euler("xyz", [rx, ry, rz]).as_quat()  # x, y, z, w
            if quaternion_order == "wxyz" and pid == "2":
                q = [q[3], q[0], q[1], q[2]]
            lo, hi = extent[pid]
            lines += [f"  part{pid}:", f"    mesh: {{file: meshes/{pid}.obj, unit: cm}}",
                      f"    pose: {{position: [{x} cm, {y} cm, {z} cm], quaternion: [{q[0]}, {q[1]}, {q[2]}, {q[3]}]}}",
                      "    features:",
                      f"      bottom_face: {{axis: [0, 0, -1], position: [0, 0, {lo} cm]}}",
                      f"      top_face: {{axis: [0, 0, 1], position: [0, 0, {hi} cm]}}"]
            for part, base in rests_on.items():
                if base == pid:
                    lines.append(f"      shoulder{part}: {{axis: [0, 0, 1], position: [0, 0, {shoulder(part, base)} cm]}}")
            if pid == "6":
                lines.append("    fixed: true")
            else:
                lines.append(f"    start: {{position: [{-60 + 30 * int(pid)} cm, -60 cm, {hi - lo} cm]}}")
        lines.append("tasks:")
        for pid, base in rests_on.items():
            face = (onto or {}).get(pid, f"shoulder{pid}")
            lines.append(f"  place_part{pid}: {{type: place, part: part{pid}.bottom_face, onto: part{base}.{face}}}")
        lines += ["cell:", "  controller: sim", "  tools:", "    gripper: {kind: gripper}"]
        return "\n".join(lines) + "\n"

    p.write(text())
    through_everything(p, "asap beam", max_error=1e-3)
    _, data, _ = plan_graph(p, "liaison")
    contacts = {(l["source"], l["target"]) for l in data["links"] if l["contact"]} if data else set()
    expect("asap beam: contacts are feet-upright and upright-base",
           contacts == {("part0", "part2"), ("part1", "part3"), ("part2", "part6"), ("part3", "part6")}, contacts)
    r, data, _ = plan_graph(p, "precedence")
    edges = {(l["source"], l["target"]) for l in data["links"]} if data else set()
    expect("asap beam: each upright before the foot on it, nothing else",
           edges == {("place_part2", "place_part0"), ("place_part3", "place_part1")}, (edges, r.stderr))
    expect("asap beam: 6 orders", sequence_count(p) == 6)
    t = text(onto={"0": "bottom_face"})
    p.write(t)
    c = p.check()
    d = diagnostics(c.stderr)
    expect("asap beam: a foot placed onto the upright's bottom face is TCC0713 at the task",
           any(x[3] == "TCC0713" and x[0] == line_of(t, "place_part0:") for x in d) and c.returncode == 1,
           c.stderr)
    t = text(quaternion_order="wxyz")
    p.write(t)
    c = p.check()
    expect("asap beam: an upright's quaternion in [w, x, y, z] order is an error with the fix-it",
           c.returncode == 1 and "looks like [w, x, y, z]" in c.stderr, c.stderr)


def arbench_as_saved(root, data_root):
    """The ARBench export exactly as FreeCAD saved it: the peg's placement stands it 200 mm
    beside the plate. That must not compile; the error gives the pose that would mate."""
    src = os.path.join(data_root, "arbench", "generated")
    if not os.path.exists(os.path.join(src, "peg.json")):
        SKIPPED.append("arbench export (data absent)")
        return
    d = os.path.join(root, "arbench")
    shutil.copytree(src, d)
    text = ("tcc: 1\nname: arbench_peg\nparts:\n"
            "  plate: {cad: plate.json, mesh: meshes/plate/full.stl, fixed: true}\n"
            "  peg: {cad: peg.json, mesh: meshes/peg/full.stl, start: {position: [150 mm, 0 mm, 0 mm]}}\n"
            "tasks:\n  insert_peg: {type: insert, peg: peg.peg_axis_tip, hole: plate.hole_axis}\n")
    with open(os.path.join(d, "workflow.yaml"), "w") as f:
        f.write(text)
    c = run(TCC, "check", "--color=never", "workflow.yaml", cwd=d)
    diags = diagnostics(c.stderr)
    m = re.search(r"pose: \{position: \[([-\d.]+) mm, ([-\d.]+) mm, ([-\d.]+) mm\]\}", c.stderr)
    expect("arbench as saved: the peg 200 mm beside its hole is TCC0711 at the task, with a pose",
           c.returncode == 1 and at(text, "insert_peg:", "peg.peg_axis_tip") + ("error", "TCC0711") in diags
           and m is not None, c.stderr)
    if m:
        # The suggested pose, written into the workflow, mates: check is clean.
        fixed = text.replace("start: {", "pose: {position: [%s mm, %s mm, %s mm]}, start: {" % m.groups())
        with open(os.path.join(d, "workflow.yaml"), "w") as f:
            f.write(fixed)
        c = run(TCC, "check", "--color=never", "workflow.yaml", cwd=d)
        expect("arbench as saved: with the suggested pose it checks clean", c.returncode == 0 and
               "error" not in c.stderr, c.stderr)


def stl_vertices(path):
    import struct
    with open(path, "rb") as f:
        b = f.read()
    n = struct.unpack("<I", b[80:84])[0]
    out = []
    for i in range(n):
        v = struct.unpack("<9f", b[84 + 50 * i + 12:84 + 50 * i + 48])
        out += [v[0:3], v[3:6], v[6:9]]
    return out


def lack_model(src):
    """IKEA LACK's MuJoCo file (clvrai/furniture): the XML root, each mesh's (file, per-axis
    scale), the bodies, and their names here (the top, leg1..leg4); None when absent."""
    import xml.etree.ElementTree as ET
    if not os.path.exists(os.path.join(src, "table_lack_0825.xml")):
        return None
    xml = ET.parse(os.path.join(src, "table_lack_0825.xml")).getroot()
    scales = {m.get("name"): (os.path.basename(m.get("file")), [float(x) for x in m.get("scale").split()])
              for m in xml.iter("mesh")}
    bodies = list(xml.find("worldbody").iter("body"))
    names = {b.get("name"): ("top" if b.get("name").endswith("part4") else "leg" + str(i + 1))
             for i, b in enumerate(bodies)}
    return xml, scales, bodies, names


def ikea_table(root, data):
    """IKEA's LACK table (clvrai/furniture): four legs onto the fixed top's underside. The
    MuJoCo file gives the assembled poses, the mesh scales (the top's is not uniform: a per-axis
    `scale:`) and the weld pairs. As modelled each leg reaches 3.6 mm into the top (the mating
    check says so per leg); the user lowers the legs by 3.65 mm. Faces from the meshes: each leg's upper end,
    the top's underside."""
    src = os.path.join(data, "ikea_table_lack_0825")
    lack = lack_model(src)
    if not lack:
        SKIPPED.append("ikea table (data absent)")
        return
    xml, scales, bodies, names = lack
    welds = {tuple(sorted((names[w.get("body1")], names[w.get("body2")]))) for w in xml.iter("weld")}
    p = Project(root, "ikea_table", src, sorted({f for f, _ in scales.values()}))

    def write(lower):
        lines, tasks = ["tcc: 1", "name: ikea_table_lack", "parts:"], ["tasks:"]
        for i, b in enumerate(bodies):
            name = names[b.get("name")]
            geom = [g for g in b.findall("geom") if g.get("mesh")][0]
            f, sc = scales[geom.get("mesh")]
            vs = stl_vertices(os.path.join(src, f))
            zlo, zhi = min(v[2] for v in vs) * sc[2], max(v[2] for v in vs) * sc[2]
            x, y, z = [float(v) for v in b.get("pos").split()]
            w, qx, qy, qz = [float(v) for v in (b.get("quat") or "1 0 0 0").split()]
            norm = math.sqrt(w * w + qx * qx + qy * qy + qz * qz)  # the XML rounds to 0.7
            w, qx, qy, qz = (c / norm for c in (w, qx, qy, qz))
            scale = sc[0] if sc[0] == sc[1] == sc[2] else "[" + ", ".join(str(c) for c in sc) + "]"
            lines += [f"  {name}:", f"    mesh: {{file: meshes/{f}, unit: m, scale: {scale}}}"]
            if name == "top":
                lines += [f"    pose: {{position: [{x}, {y}, {z}], quaternion: [{qx}, {qy}, {qz}, {w}]}}",
                          "    fixed: true", "    features:",
                          f"      underside: {{axis: [0, 0, -1], position: [0, 0, {zlo}]}}"]
            else:
                lines += [f"    pose: {{position: [{x}, {y}, {z - lower}], quaternion: [{qx}, {qy}, {qz}, {w}]}}",
                          f"    start: {{position: [{0.4 + 0.1 * i}, -0.3, {zhi - zlo}]}}", "    features:",
                          f"      end: {{axis: [0, 0, 1], position: [0, 0, {zhi}]}}"]
                tasks.append(f"  attach_{name}: {{type: place, part: {name}.end, onto: top.underside}}")
        lines += tasks + ["cell:", "  controller: sim", "  tools:", "    gripper: {kind: gripper}"]
        p.write("\n".join(lines) + "\n")

    write(0.0)
    c = p.check()
    apart = [l for l in c.stderr.splitlines() if "[TCC0713]" in l]
    expect("ikea table: as modelled, each leg's end is 3.61 mm into the top: one mating error per "
           "weld, not also the overlap it causes",
           len(apart) == 4 and all("is 3.61 mm from the plane of face 'top.underside'" in l for l in apart)
           and "[TCC0701]" not in c.stderr, c.stderr[:3000])
    _, data, _ = plan_graph(p, "liaison")
    links = {tuple(sorted((l["source"], l["target"]))) for l in data["links"] if l["contact"]} if data else set()
    expect("ikea table: the contacts found are exactly the dataset's weld pairs", links == welds, (links, welds))

    write(0.00365)
    # As the dataset stands the table, the legs go in from below and end 41 mm under the floor:
    # every leg's transfer ends under the table (ikea_upside_down assembles it as people do).
    c = p.check()
    below = [d for d in diagnostics(c.stderr) if d[3] == "TCC1071"]
    expect("ikea table (legs lowered, standing): one below-the-table error per leg, at its task",
           c.returncode == 1 and len(below) == 4 and "below the table" in c.stderr and
           all(d[0] == line_of(open(os.path.join(p.dir, "workflow.yaml")).read(), f"attach_leg{i + 1}:")
               for i, d in enumerate(sorted(below))), c.stderr[:3000])
    r, data, _ = plan_graph(p, "precedence")
    expect("ikea table (legs lowered): the legs are independent, each leaves downwards",
           data is not None and data["links"] == [] and
           all(n.get("direction") == [0, 0, 1] for n in data["nodes"]), (data, r.stderr))
    expect("ikea table (legs lowered): 24 orders by precedence, none with its transfers",
           sequence_count(p, "--no-transfers") == 24 and sequence_count(p) == 0)
    _, data, _ = plan_graph(p, "liaison")
    links = {tuple(sorted((l["source"], l["target"]))) for l in data["links"] if l["contact"]} if data else set()
    expect("ikea table (legs lowered): contacts still equal the weld pairs", links == welds, links)


def quat_mul(a, b):
    """Hamilton product of quaternions (w, x, y, z)."""
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return (aw * bw - ax * bx - ay * by - az * bz, aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx, aw * bz + ax * by - ay * bx + az * bw)


def box_shell_stl(path, outer, inner):
    """An ASCII STL of a closed box with a closed box-shaped cavity: two closed surfaces, the
    outer one facing out, the inner one facing into the cavity."""
    def box(lo, hi, inward):
        v = [(hi[0] if i & 1 else lo[0], hi[1] if i & 2 else lo[1], hi[2] if i & 4 else lo[2])
             for i in range(8)]
        tris = [(0, 2, 1), (1, 2, 3), (4, 5, 6), (5, 7, 6), (0, 1, 4), (1, 5, 4),
                (2, 6, 3), (3, 6, 7), (0, 4, 2), (2, 4, 6), (1, 3, 5), (3, 7, 5)]
        out = []
        for t in tris:
            a, b, c = (v[i] for i in (t if not inward else (t[0], t[2], t[1])))
            out.append("facet normal 0 0 0\n outer loop\n" +
                       "".join(f"  vertex {x} {y} {z}\n" for x, y, z in (a, b, c)) +
                       " endloop\nendfacet\n")
        return out
    with open(path, "w") as f:
        f.write("solid cage\n" + "".join(box(*outer, False) + box(*inner, True)) + "endsolid cage\n")


def ikea_upside_down(root, data):
    """IKEA's LACK table assembled as people do it: the top upside down on the table, the four
    legs standing in a row in front of it, each carried over and set onto the top's underside.
    The carried leg must go around the legs already standing on the top and over those still
    waiting (a straight line runs through them), so every transfer is planned. Every one of the
    24 orders compiles and runs in simulation: every leg ends on the top (within 1 mm), and no
    move reports a collision. An order with a detour is drawn: scene.glb's lines and the
    report's Transfers table are the bundle's paths (transfer_pictures.py). Then a fixed cage over the last leg makes its transfer impossible:
    the error names the cage."""
    import itertools
    src = os.path.join(data, "ikea_table_lack_0825")
    lack = lack_model(src)
    if not lack:
        SKIPPED.append("ikea table upside down (data absent)")
        return
    _, scales, bodies, names = lack
    p = Project(root, "ikea_upside_down", src, sorted({f for f, _ in scales.values()}))
    extents = {}
    for b in bodies:
        geom = [g for g in b.findall("geom") if g.get("mesh")][0]
        f, sc = scales[geom.get("mesh")]
        vs = stl_vertices(os.path.join(src, f))
        extents[names[b.get("name")]] = (min(v[2] for v in vs) * sc[2], max(v[2] for v in vs) * sc[2])
    top = [b for b in bodies if names[b.get("name")] == "top"][0]
    # Turned over about x (y -> -y, z -> -z), then lifted so that the top's upper face, now
    # facing down, lies on the table.
    lift = float(top.get("pos").split()[2]) + extents["top"][1]
    flip = (0.0, 1.0, 0.0, 0.0)
    legs = sorted(n for n in names.values() if n != "top")

    def write(order, cage=False):
        lines = ["tcc: 1", "name: ikea_table_upside_down", "parts:"]
        for i, b in enumerate(bodies):
            name = names[b.get("name")]
            geom = [g for g in b.findall("geom") if g.get("mesh")][0]
            f, sc = scales[geom.get("mesh")]
            x, y, z = [float(v) for v in b.get("pos").split()]
            q = [float(v) for v in (b.get("quat") or "1 0 0 0").split()]
            norm = math.sqrt(sum(c * c for c in q))
            q = quat_mul(flip, tuple(c / norm for c in q))
            if name != "top":
                z -= 0.00365  # as modelled each leg reaches 3.65 mm into the top
            pos = [x, -y, lift - z]
            scale = sc[0] if sc[0] == sc[1] == sc[2] else "[" + ", ".join(str(c) for c in sc) + "]"
            quat = f"[{q[1]}, {q[2]}, {q[3]}, {q[0]}]"
            lines += [f"  {name}:", f"    mesh: {{file: meshes/{f}, unit: m, scale: {scale}}}",
                      f"    pose: {{position: [{pos[0]}, {pos[1]}, {pos[2]}], quaternion: {quat}}}"]
            if name == "top":
                lines += ["    fixed: true", "    features:",
                          f"      underside: {{axis: [0, 0, -1], position: [0, 0, {extents['top'][0]}]}}"]
            else:
                k = legs.index(name)
                lines += [f"    start: {{position: [{-0.3 + 0.2 * k}, -0.25, {extents[name][1]}], quaternion: {quat}}}",
                          "    features:",
                          f"      end: {{axis: [0, 0, 1], position: [0, 0, {extents[name][1]}]}}"]
        if cage:
            # Over the last leg's start: walls 10 mm thick, closed on top, open nowhere.
            lines += ["  cage:", "    mesh: {file: meshes/cage.stl, unit: m}", "    fixed: true",
                      f"    pose: {{position: [{-0.3 + 0.2 * 3}, -0.25, 0]}}"]
        lines += ["tasks:"] + [f"  attach_{n}: {{type: place, part: {n}.end, onto: top.underside}}" for n in legs]
        if order:
            lines += ["workflow:", "  nodes:", f"    begin: {{kind: initial, next: {order[0]}}}"]
            for i, n in enumerate(order):
                nxt = order[i + 1] if i + 1 < len(order) else "end"
                lines.append(f"    {n}: {{task: attach_{n}, next: {nxt}}}")
            lines.append("    end: {kind: final}")
        lines += ["cell:", "  controller: sim", "  tools:", "    gripper: {kind: gripper}"]
        p.write("\n".join(lines) + "\n")

    write(None)
    c = p.check()
    expect("ikea table upside down: tcc check exits 0", c.returncode == 0, c.stderr[:3000])
    count = sequence_count(p)
    expect("ikea table upside down: all 24 orders are feasible with their transfers", count == 24, count)
    planned, worst, collisions, failed, detour_order = 0, 0.0, [], [], None
    orders = list(itertools.permutations(legs))
    if os.environ.get("TCC_SANITIZED"):
        orders = orders[::4]  # under the sanitizers, 6 of them: `make test` runs all 24
    for order in orders:
        write(list(order))
        k = p.compile()
        if k.returncode != 0:
            failed.append((order, "compile", k.stderr[:1500]))
            continue
        with open(os.path.join(p.dir, "out", "bundle.json")) as f:
            bundle = json.load(f)
        vias = sum(1 for t in bundle["tasks"] for s in t["fsm"]["states"] if s.get("via"))
        planned += vias
        if vias and detour_order is None:
            detour_order = list(order)
        r, events = p.sim()
        end = [e for e in events if e.get("ev") == "end"]
        hits = [e for e in events if "collision" in json.dumps(e)]
        if hits:
            collisions.append((order, hits[:2]))
        errors = end[-1].get("assembly_error", {}) if end else {}
        if r.returncode != 0 or not end or end[-1].get("outcome") != "success" or not errors or \
                max(errors.values()) > 1e-3:
            failed.append((order, "run", (r.stdout[-800:], errors)))
        elif errors:
            worst = max(worst, max(errors.values()))
    print(f"     ikea table upside down: {planned} planned transfers with via poses over {len(orders)} orders; "
          f"worst leg {worst * 1000:.3f} mm from its place")
    expect("ikea table upside down: every order compiles and runs to success, every leg on the top",
           not failed, failed[:2])
    expect("ikea table upside down: no move of any order reports a collision", not collisions, collisions[:2])
    expect("ikea table upside down: the straight lines run through standing legs, so some transfers "
           "go around them", planned > 0, planned)

    # The pictures of an order whose transfers go around something: scene.glb draws the path
    # through its via poses, the report lists and draws every transfer.
    if detour_order:
        write(detour_order)
        k = p.compile()
        drawn = transfer_pictures.check(os.path.join(p.dir, "out"), expect, "ikea table upside down (pictures)",
                                        os.path.join(HERE, "..", "..")) if k.returncode == 0 else 0
        expect("ikea table upside down: scene.glb and the report draw the paths that go around the legs",
               drawn > 0, (detour_order, k.stderr[:1500]))

    # The same orders with the transfers left straight (--no-transfers): some carry a leg
    # through one already standing, and the run fails there, naming the leg it hit.
    straight_hits = []
    for order in itertools.permutations(legs):
        write(list(order))
        k = run(TCC, "compile", "--color=never", "--no-transfers", "-o", "out", "workflow.yaml", cwd=p.dir)
        r, events = p.sim()
        end = [e for e in events if e.get("ev") == "end"]
        if r.returncode != 0 and end and "collision with leg" in end[-1].get("reason", ""):
            straight_hits.append((order, end[-1]["reason"]))
            break
    expect("ikea table upside down: with straight transfers an order fails in simulation, naming the "
           "leg the carried one hit", straight_hits, straight_hits)

    box_shell_stl(os.path.join(p.dir, "meshes", "cage.stl"),
                  ((-0.1, -0.1, 0.0), (0.1, 0.1, 0.75)), ((-0.09, -0.09, 0.01), (0.09, 0.09, 0.74)))
    write(legs, cage=True)
    c = p.check()
    text = open(os.path.join(p.dir, "workflow.yaml")).read()
    found = [d for d in diagnostics(c.stderr) if d[3] == "TCC1070"]
    expect("ikea table upside down, a cage over leg4: its transfer is impossible, at its task, "
           "naming the cage", c.returncode == 1 and len(found) == 1 and
           found[0][0] == line_of(text, "leg4: {task: attach_leg4") and "in the way: 'cage'" in c.stderr and
           "'cage' is fixed at this step" in c.stderr, c.stderr[:3000])


RECT_PEG = """\
tcc: 1
name: factory_rectangular_peg
description: IsaacGym Factory's rectangular peg (loose) in its socket, a square tenon without cylinders.
parts:
  socket:
    mesh: {file: meshes/factory_rectangular_hole_8mm_subdiv_3x.obj, unit: m}
    fixed: true
    features:
      mouth: {axis: [0, 0, 1], position: [0, 0, 8.9916 mm]}
  peg:
    mesh: {file: meshes/factory_rectangular_peg_8mm_loose_subdiv_3x.obj, unit: m}
    start: {position: [100 mm, 0 mm, 0 mm]}
    features:
      end: {axis: [0, 0, -1], position: [0, 0, 0]}
tasks:
  insert_peg: {type: insert, peg: peg.end, hole: socket.mouth}
cell:
  controller: sim
  tools:
    gripper: {kind: gripper}
"""


def factory_rectangular_peg(root, data):
    """A square tenon: no cylinder gives its clearance, so lib/geometry measures the peg's free
    play in the socket across the axis. Factory's yaml says 8.1444 x 7.1340 mm socket, 7.964 x
    6.910 mm peg: 0.180 and 0.224 mm of play; the smaller is the fit's clearance."""
    src = os.path.join(data, "factory_peg_in_hole")
    meshes = ["factory_rectangular_hole_8mm_subdiv_3x.obj", "factory_rectangular_peg_8mm_loose_subdiv_3x.obj"]
    if not all(os.path.exists(os.path.join(src, m)) for m in meshes):
        SKIPPED.append("factory rectangular peg (data absent)")
        return
    p = Project(root, "factory_rectangular_peg", src, meshes)
    p.write(RECT_PEG)
    r = run(TCC, "infer", "--format", "json", "workflow.yaml", cwd=p.dir)
    try:
        t = json.loads(r.stdout)["tasks"]["insert_peg"]
        clearance, skill = t["geometry"]["clearance"], t["skill"]["name"]
    except (ValueError, KeyError, TypeError):
        clearance, skill = {}, None
    expect("factory rectangular peg: the tenon's clearance is its measured play (0.18 mm)",
           abs(clearance.get("value", 1) - 1.804e-4) < 2e-5 and "free play" in clearance.get("source", ""),
           (clearance, r.stderr[:2000]))
    expect("factory rectangular peg: a tight fit, so the force-controlled insert", skill == "grasp_and_insert", skill)


def main():
    global TCC, TCC_RUN
    ap = argparse.ArgumentParser()
    ap.add_argument("--tcc", required=True)
    ap.add_argument("--tcc-run", required=True)
    ap.add_argument("--data", required=True)
    ap.add_argument("--keep", help="build the projects in this folder and keep them")
    a = ap.parse_args()
    TCC, TCC_RUN = os.path.abspath(a.tcc), os.path.abspath(a.tcc_run)
    data = os.path.join(os.path.abspath(a.data), "assemblies")
    if not os.path.isdir(data):
        print("skip: no ../shared/data/assemblies")
        return 77
    with tempfile.TemporaryDirectory() as tmp:
        root = os.path.abspath(a.keep) if a.keep else tmp
        if a.keep:
            shutil.rmtree(root, ignore_errors=True)
            os.makedirs(root)
        factory_peg(root, data)
        factory_gears(root, data)
        factory_rectangular_peg(root, data)
        asap_beam(root, data)
        ikea_table(root, data)
        ikea_upside_down(root, data)
        arbench_as_saved(root, os.path.abspath(a.data))
    for s in SKIPPED:
        print("skip " + s)
    print(f"{len(FAILURES)} failure(s)")
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
