#!/usr/bin/env python3
"""Generates the CAD side of the shipped examples: ARBench part JSON, binary STL meshes (mm,
part-local) and step_to_meshes placements.csv. The workflow.yaml files are written by hand, except
kitting's (examples/generator/kitting.py writes its workflow and world files too).

  examples/generate.py          rewrite the generated files
  examples/generate.py --check  exit 1 if any generated file differs from what is committed

All geometry is the project's own (no third-party data is copied).
"""

import argparse
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

from generator import meshes  # noqa: E402
from generator.arbench import Part  # noqa: E402
from generator.kitting import kitting  # noqa: E402

MM = 1e-3


def compressor():
    """Seed 001's use case: the housing with two bores, two rotors, the lid."""
    files = {}
    bore_depth = 192.0
    small_d, big_d = 61.0, 75.5           # rotor diameters (Table II)
    small_bore, big_bore = 61.1, 75.58     # clearances 0.1 mm and 0.08 mm (diametral)
    small_stub, big_stub = 20.0, 25.0      # rotor shaft ends that go through the lid
    lid_small_hole, lid_big_hole = 22.0, 27.0  # loose fit (2 mm) for the shaft ends
    height, cell = 200.0, 120.0

    housing = Part("housing")
    for label, x, d in (("bore_small", -60.0, small_bore), ("bore_big", 60.0, big_bore)):
        # A hole's cylinder axis comes out of FreeCAD pointing into the material (-z) here.
        housing.cylinder(label, (x * MM, 0, (height - bore_depth) * MM), (0, 0, -1), d / 2 * MM,
                         (-bore_depth * MM, 0.0), -bore_depth * MM)
    housing.plane("top_face", (-120 * MM, -60 * MM, height * MM), (0, 0, 1), (0.0, 240 * MM),
                  (0.0, 120 * MM), (0, 0, height * MM))
    housing.vertex("corner", (-120 * MM, -60 * MM, 0.0))
    housing.solid(+1, "box", (240, 120, height), (0, 0, height / 2))
    housing.solid(-1, "cyl", (small_bore, bore_depth), (-60, 0, height - bore_depth / 2))
    housing.solid(-1, "cyl", (big_bore, bore_depth), (60, 0, height - bore_depth / 2))
    files["parts/housing.json"] = housing.to_json()
    files["meshes/housing/full.stl"] = meshes.block_with_holes(
        2, cell, height, {0: (small_bore, bore_depth, False), 1: (big_bore, bore_depth, False)}
    ).stl_bytes("tcc examples/generate.py housing mm")
    files["meshes/housing/placements.csv"] = housing.placement_csv()

    for label, x, d, stub in (("small_rotor", -60.0, small_d, small_stub),
                              ("big_rotor", 60.0, big_d, big_stub)):
        rotor = Part(label, (x * MM, 0, (height - bore_depth) * MM))
        rotor.cylinder("shaft", (0, 0, 0), (0, 0, 1), d / 2 * MM, (0.0, bore_depth * MM), 0.0)
        rotor.cylinder("stub", (0, 0, bore_depth * MM), (0, 0, 1), stub / 2 * MM, (0.0, 40 * MM), 40 * MM)
        rotor.circle("tip_edge", (0, 0, 0), (0, 0, 1), d / 2 * MM)
        rotor.vertex("grasp", (0, 0, (bore_depth + 25) * MM))
        rotor.solid(+1, "cyl", (d, bore_depth), (0, 0, bore_depth / 2))
        rotor.solid(+1, "cyl", (stub, 40), (0, 0, bore_depth + 20))
        files[f"parts/{label}.json"] = rotor.to_json()
        files[f"meshes/{label}/full.stl"] = meshes.stepped_cylinder([(d, bore_depth), (stub, 40.0)]).stl_bytes(
            f"tcc examples/generate.py {label} mm")
        files[f"meshes/{label}/placements.csv"] = rotor.placement_csv()

    lid = Part("housing_lid", (0, 0, height * MM))
    lid.plane("bottom_face", (-120 * MM, -60 * MM, 0.0), (0, 0, -1), (0.0, 240 * MM), (0.0, 120 * MM), (0, 0, 0))
    for label, x, d in (("hole_small", -60.0, lid_small_hole), ("hole_big", 60.0, lid_big_hole)):
        lid.cylinder(label, (x * MM, 0, 0), (0, 0, -1), d / 2 * MM, (-20 * MM, 0.0), -20 * MM)
    lid.vertex("grasp", (0, 0, 20 * MM))
    lid.solid(+1, "box", (240, 120, 20), (0, 0, 10))
    lid.solid(-1, "cyl", (lid_small_hole, 20), (-60, 0, 10))
    lid.solid(-1, "cyl", (lid_big_hole, 20), (60, 0, 10))
    files["parts/housing_lid.json"] = lid.to_json()
    files["meshes/housing_lid/full.stl"] = meshes.block_with_holes(
        2, cell, 20.0, {0: (lid_small_hole, 20.0, True), 1: (lid_big_hole, 20.0, True)}
    ).stl_bytes("tcc examples/generate.py housing_lid mm")
    files["meshes/housing_lid/placements.csv"] = lid.placement_csv()
    return files


def peg_in_hole():
    """One peg, one plate: a 12 mm blind hole, a 11.96 mm peg (0.04 mm clearance); a clamp of
    the fixture between the peg's start and the hole."""
    files = {}
    plate = Part("plate")
    plate.cylinder("hole", (0, 0, 5 * MM), (0, 0, -1), 6.0 * MM, (-15 * MM, 0.0), -15 * MM)
    plate.plane("top_face", (-40 * MM, -40 * MM, 20 * MM), (0, 0, 1), (0.0, 80 * MM), (0.0, 80 * MM), (0, 0, 20 * MM))
    plate.solid(+1, "box", (80, 80, 20), (0, 0, 10))
    plate.solid(-1, "cyl", (12.0, 15), (0, 0, 12.5))
    files["parts/plate.json"] = plate.to_json()
    files["meshes/plate/full.stl"] = meshes.block_with_holes(1, 80.0, 20.0, {0: (12.0, 15.0, False)}).stl_bytes(
        "tcc examples/generate.py plate mm")
    files["meshes/plate/placements.csv"] = plate.placement_csv()

    peg = Part("peg", (0, 0, 5 * MM))
    peg.cylinder("shaft", (0, 0, 0), (0, 0, 1), 11.96 / 2 * MM, (0.0, 40 * MM), 0.0)
    peg.vertex("grasp", (0, 0, 32 * MM))
    peg.solid(+1, "cyl", (11.96, 40), (0, 0, 20))
    files["parts/peg.json"] = peg.to_json()
    files["meshes/peg/full.stl"] = meshes.stepped_cylinder([(11.96, 40.0)]).stl_bytes("tcc examples/generate.py peg mm")
    files["meshes/peg/placements.csv"] = peg.placement_csv()
    # A clamp of the fixture stands between where the peg waits and the hole: carried straight
    # across, the peg would hit it, so tcc plans the transfer over it (spec/motion.md).
    files["meshes/clamp.stl"] = meshes.box(30.0, 60.0, 180.0).stl_bytes("tcc examples/generate.py clamp mm")
    return files


def cranfield():
    """The Cranfield assembly benchmark (Collins, Palmer and Rathmill 1985): a back faceplate, two
    square pegs, two round pegs, a shaft, a separator, a pendulum and a front faceplate, on a
    fixed table. Everything is inserted or placed from above. The dimensions follow the
    benchmark's published drawings approximately (the original drawing sheet was not available);
    what matters is what blocks what: the square pegs and the shaft carry collars under the
    separator and the pendulum, and the front faceplate closes the stack onto the pegs' ends."""
    files = {}
    cell, plate_t = 20.0, 10.0
    gap_top = 50.0                      # underside of the front faceplate
    sq, sq_hole = 12.0, 12.1            # square pegs and their pockets
    rd, rd_hole = 10.0, 10.1            # round pegs
    sh, sh_hole = 12.0, 12.1            # shaft
    collar_sq, collar_rd = 18.0, 20.0   # collars under the separator and the pendulum
    blind_back, blind_front = 8.0, 6.0  # pocket depths
    peg_len = gap_top + blind_front - (plate_t - blind_back)  # from pocket bottom to socket bottom
    # Cell indices on the 9 x 7 faceplates (cell centres at x = -80..80, y = -60..60 mm).
    cells = {"square_peg_1": (1, 1), "square_peg_2": (7, 1), "round_peg_1": (1, 5),
             "round_peg_2": (7, 5), "shaft": (4, 5)}

    def centre(c):
        return (-80.0 + 20.0 * c[0], -60.0 + 20.0 * c[1])

    table = Part("table", (0, 0, -20 * MM))
    table.plane("top_face", (-150 * MM, -100 * MM, 20 * MM), (0, 0, 1), (0.0, 300 * MM), (0.0, 200 * MM),
                (0, 0, 20 * MM))
    table.solid(+1, "box", (300, 200, 20), (0, 0, 10))
    files["parts/table.json"] = table.to_json()
    files["meshes/table/full.stl"] = meshes.box(300, 200, 20).stl_bytes("tcc examples/generate.py table mm")

    def faceplate(label, z0, side, depth):
        part = Part(label, (0, 0, z0 * MM))
        holes = {}
        bottom_z = plate_t - depth if side == "top" else depth
        down = (0, 0, -1)
        part.plane("bottom_face", (-90 * MM, -70 * MM, 0.0), down, (0.0, 180 * MM), (0.0, 140 * MM), (0, 0, 0))
        part.plane("top_face", (-90 * MM, -70 * MM, plate_t * MM), (0, 0, 1), (0.0, 180 * MM), (0.0, 140 * MM),
                   (0, 0, plate_t * MM))
        part.solid(+1, "box", (180, 140, plate_t), (0, 0, plate_t / 2))
        # The pocket's end face looks into the pocket: up for pockets from the top.
        end_normal = (0, 0, 1) if side == "top" else (0, 0, -1)
        for name, c in sorted(cells.items()):
            x, y = centre(c)
            kind = "square" if name.startswith("square") else "round"
            size = sq_hole if kind == "square" else rd_hole if name.startswith("round") else sh_hole
            holes[c] = (kind, size, depth, side)
            suffix = name.split("_")[-1]
            if kind == "square":
                fname = ("square_hole_" if side == "top" else "socket_square_") + suffix
                part.plane(fname, ((x - size / 2) * MM, (y - size / 2) * MM, bottom_z * MM), end_normal,
                           (0.0, size * MM), (0.0, size * MM), (x * MM, y * MM, bottom_z * MM))
                part.solid(-1, "box", (size, size, depth), (x, y, (bottom_z + plate_t) / 2 if side == "top" else depth / 2))
            else:
                if name == "shaft":
                    fname = "shaft_hole" if side == "top" else "socket_shaft"
                else:
                    fname = ("round_hole_" if side == "top" else "socket_round_") + suffix
                # ARBench's hole axes point either way; give both signs so readers cannot rely on it.
                flip = suffix == "1"
                if side == "top":
                    axis, c0 = ((0, 0, -1), plate_t) if flip else ((0, 0, 1), bottom_z)
                else:
                    axis, c0 = ((0, 0, 1), 0.0) if flip else ((0, 0, -1), depth)
                part.cylinder(fname, (x * MM, y * MM, c0 * MM), axis, size / 2 * MM, (0.0, depth * MM), 0.0)
                if side == "bottom":
                    part.plane(fname + "_end", ((x - size / 2) * MM, (y - size / 2) * MM, depth * MM), end_normal,
                               (0.0, size * MM), (0.0, size * MM), (x * MM, y * MM, depth * MM))
                part.solid(-1, "cyl", (size, depth), (x, y, (bottom_z + plate_t) / 2 if side == "top" else depth / 2))
        mesh = meshes.grid_plate(9, 7, cell, plate_t, holes)
        files[f"parts/{label}.json"] = part.to_json()
        files[f"meshes/{label}/full.stl"] = mesh.stl_bytes(f"tcc examples/generate.py {label} mm")
        files[f"meshes/{label}/placements.csv"] = part.placement_csv()

    faceplate("back_faceplate", 0.0, "top", blind_back)
    faceplate("front_faceplate", gap_top, "bottom", blind_front)

    z_peg = plate_t - blind_back  # pocket bottom: every peg stands on it
    spigot, collar_h = blind_back, 4.0
    for name in ("square_peg_1", "square_peg_2", "round_peg_1", "round_peg_2", "shaft"):
        x, y = centre(cells[name])
        part = Part(name, (x * MM, y * MM, z_peg * MM))
        if name.startswith("square"):
            steps = [(sq, spigot), (collar_sq, collar_h), (sq, peg_len - spigot - collar_h)]
            mesh = meshes.stepped_prism(steps)
            part.plane("end_face", (-sq / 2 * MM, -sq / 2 * MM, 0.0), (0, 0, -1), (0.0, sq * MM), (0.0, sq * MM), (0, 0, 0))
            part.plane("collar_top", (-collar_sq / 2 * MM, -collar_sq / 2 * MM, (spigot + collar_h) * MM), (0, 0, 1),
                       (0.0, collar_sq * MM), (0.0, collar_sq * MM),
                       ((sq + collar_sq) / 4 * MM, 0, (spigot + collar_h) * MM))
            part.solid(+1, "box", (sq, sq, peg_len), (0, 0, peg_len / 2))
            part.solid(+1, "box", (collar_sq, collar_sq, collar_h), (0, 0, spigot + collar_h / 2))
            part.solid(-1, "box", (sq, sq, collar_h), (0, 0, spigot + collar_h / 2))
        elif name.startswith("round"):
            mesh = meshes.stepped_cylinder([(rd, peg_len)], n=64)
            part.cylinder("shaft", (0, 0, 0), (0, 0, 1), rd / 2 * MM, (0.0, peg_len * MM), 0.0)
            part.solid(+1, "cyl", (rd, peg_len), (0, 0, peg_len / 2))
        else:
            mesh = meshes.stepped_cylinder([(sh, spigot), (collar_rd, collar_h), (sh, peg_len - spigot - collar_h)], n=64)
            part.cylinder("spigot", (0, 0, 0), (0, 0, 1), sh / 2 * MM, (0.0, spigot * MM), 0.0)
            part.plane("collar_top", (-collar_rd / 2 * MM, -collar_rd / 2 * MM, (spigot + collar_h) * MM), (0, 0, 1),
                       (0.0, collar_rd * MM), (0.0, collar_rd * MM),
                       ((sh + collar_rd) / 4 * MM, 0, (spigot + collar_h) * MM))
            part.cylinder("upper", (0, 0, (spigot + collar_h) * MM), (0, 0, 1), sh / 2 * MM,
                          (0.0, (peg_len - spigot - collar_h) * MM), 0.0)
            part.solid(+1, "cyl", (sh, peg_len), (0, 0, peg_len / 2))
            part.solid(+1, "cyl", (collar_rd, collar_h), (0, 0, spigot + collar_h / 2))
            part.solid(-1, "cyl", (sh, collar_h), (0, 0, spigot + collar_h / 2))
        top = peg_len
        part.plane("top_face", (-sq / 2 * MM, -sq / 2 * MM, top * MM), (0, 0, 1), (0.0, sq * MM), (0.0, sq * MM),
                   (0, 0, top * MM))
        part.vertex("grasp", (0, 0, (top - 10) * MM))
        files[f"parts/{name}.json"] = part.to_json()
        files[f"meshes/{name}/full.stl"] = mesh.stl_bytes(f"tcc examples/generate.py {name} mm")
        files[f"meshes/{name}/placements.csv"] = part.placement_csv()

    z_bar = z_peg + spigot + collar_h  # on the collars
    bar_t = 6.0
    # The separator: a bar over the two square pegs' collars, with two square through holes.
    sx, sy = centre(cells["square_peg_1"])
    sep = Part("separator", (0, sy * MM, z_bar * MM))
    sep.plane("bottom_face", (-70 * MM, -10 * MM, 0.0), (0, 0, -1), (0.0, 140 * MM), (0.0, 20 * MM), (0, 0, 0))
    sep.plane("top_face", (-70 * MM, -10 * MM, bar_t * MM), (0, 0, 1), (0.0, 140 * MM), (0.0, 20 * MM), (0, 0, bar_t * MM))
    for label, x in (("square_hole_1", -60.0), ("square_hole_2", 60.0)):
        sep.vertex(label, (x * MM, 0, 0))
        sep.solid(-1, "box", (sq_hole, sq_hole, bar_t), (x, 0, bar_t / 2))
    sep.solid(+1, "box", (140, 20, bar_t), (0, 0, bar_t / 2))
    files["parts/separator.json"] = sep.to_json()
    files["meshes/separator/full.stl"] = meshes.grid_plate(
        7, 1, cell, bar_t, {(0, 0): ("square", sq_hole, bar_t, "through"), (6, 0): ("square", sq_hole, bar_t, "through")}
    ).stl_bytes("tcc examples/generate.py separator mm")
    files["meshes/separator/placements.csv"] = sep.placement_csv()

    # The pendulum: a bar hanging from the shaft (its top cell has the bore), resting on the collar.
    px, py = centre(cells["shaft"])
    pend = Part("pendulum", (px * MM, (py - 20) * MM, z_bar * MM))
    pend.plane("bottom_face", (-10 * MM, -30 * MM, 0.0), (0, 0, -1), (0.0, 20 * MM), (0.0, 60 * MM), (0, 0, 0))
    pend.cylinder("bore", (0, 20 * MM, 0), (0, 0, 1), sh_hole / 2 * MM, (0.0, bar_t * MM), 0.0)
    # Grasped at the far end of the bar: at the middle, the gripper's body (30 mm across) would
    # come down onto the shaft, which stands 42 mm above the bore.
    pend.vertex("grasp", (0, -20 * MM, bar_t * MM))
    pend.solid(+1, "box", (20, 60, bar_t), (0, 0, bar_t / 2))
    pend.solid(-1, "cyl", (sh_hole, bar_t), (0, 20, bar_t / 2))
    files["parts/pendulum.json"] = pend.to_json()
    files["meshes/pendulum/full.stl"] = meshes.grid_plate(
        1, 3, cell, bar_t, {(0, 2): ("round", sh_hole, bar_t, "through")}
    ).stl_bytes("tcc examples/generate.py pendulum mm")
    files["meshes/pendulum/placements.csv"] = pend.placement_csv()
    return files


def airplane():
    """Seed 000's YCB airplane, modelled by the project: a fuselage with a wing seat and two
    screw holes, a main wing with a through hole, and a screw (one mesh for both screws, the
    model master). Features are given inline in workflow.yaml (no CAD export)."""
    files = {}
    # Fuselage: 200 x 40 x 40 mm as five 40 mm cells; blind M4 core holes (4.2 mm) under the
    # wing (cell 2, x = 0, 15 mm deep) and at the rear (cell 0, x = -80 mm, 18 mm deep: the
    # 16 mm screw goes straight into the body there).
    files["meshes/body.stl"] = meshes.block_with_holes(
        5, 40.0, 40.0, {0: (4.2, 18.0, False), 2: (4.2, 15.0, False)}, n=64).stl_bytes("tcc examples/generate.py body mm")
    # Main wing: 180 x 60 x 6 mm as three 60 mm cells along its length; a 4.5 mm through hole
    # in the middle.
    files["meshes/wing.stl"] = meshes.block_with_holes(
        3, 60.0, 6.0, {1: (4.5, 6.0, True)}, n=64).stl_bytes("tcc examples/generate.py wing mm")
    # Screw: 4 mm shank, 16 mm long, 7 mm x 3 mm head.
    files["meshes/screw.stl"] = meshes.stepped_cylinder([(4.0, 16.0), (7.0, 3.0)], n=32).stl_bytes(
        "tcc examples/generate.py screw mm")
    return files


EXAMPLES = {"airplane": airplane, "compressor": compressor, "cranfield": cranfield, "kitting": kitting,
            "peg_in_hole": peg_in_hole}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--check", action="store_true", help="compare instead of writing")
    ap.add_argument("names", nargs="*", help="examples to generate (default: all)")
    args = ap.parse_args()
    stale = []
    for name in args.names or sorted(EXAMPLES):
        for rel, data in sorted(EXAMPLES[name]().items()):
            path = os.path.join(HERE, name, rel)
            blob = data.encode() if isinstance(data, str) else data
            if args.check:
                try:
                    with open(path, "rb") as f:
                        same = f.read() == blob
                except OSError:
                    same = False
                if not same:
                    stale.append(os.path.relpath(path, os.path.dirname(HERE)))
                continue
            os.makedirs(os.path.dirname(path), exist_ok=True)
            tmp = path + ".tmp"
            with open(tmp, "wb") as f:
                f.write(blob)
            os.replace(tmp, path)
    if stale:
        print("generated files differ from examples/generate.py's output (run it):")
        for s in stale:
            print("  " + s)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
