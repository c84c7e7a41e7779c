tcc: 1
name: case
parts:
  plate:
    mesh: plate.stl
    fixed: true
    features:
      top: {axis: [0, 0, 1], position: [0, 0, 10 mm]}
  block:
    mesh: block.stl
    pose: {position: [0, 0, 10 mm]}
    start: {position: [0, 300 mm, 10 mm]}
    features:
      bottom: {axis: [0, 0, -1], position: [0, 0, 0]}
  # A closed box over where the block starts: no way in for the gripper.
  cage:
    mesh: cage.stl
    pose: {position: [0, 300 mm, 0]}
    fixed: true
tasks:
  place_block: {type: place, part: block.bottom, onto: plate.top}
cell:
  controller: sim
  tools:
    gripper: {kind: gripper}
