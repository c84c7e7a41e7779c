# yaml-language-server: $schema=../../spec/schema/workflow.schema.json
#
# The smallest assembly: one peg into a blind hole in a plate, 0.04 mm diametral clearance, and
# a clamp of the fixture in the way of a straight transfer.
tcc: 1
name: peg_in_hole
description: One peg into one plate

parts:
  plate:
    cad: parts/plate.json
    mesh: meshes/plate/full.stl
    fixed: true
  peg:
    cad: parts/peg.json
    mesh: meshes/peg/full.stl
    start: {position: [150 mm, 0 mm, 0 mm]}
  # A clamp of the fixture between the peg's start and the hole: the transfer goes over it.
  clamp:
    mesh: meshes/clamp.stl
    fixed: true
    pose: {position: [80 mm, 0 mm, 0 mm]}

tasks:
  insert_peg:
    type: insert
    peg: peg.shaft
    hole: plate.hole

cell:
  controller: sim
  tools:
    gripper: {kind: gripper}
  agents:
    # A UR5e beside the plate (a UR3e's force sensor, 30 N, is below the insertion force).
    robot: {kind: robot, model: UR5e, base: {position: [400 mm, -300 mm, 0]}}
