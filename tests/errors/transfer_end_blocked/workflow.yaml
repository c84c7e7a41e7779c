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
    start: {position: [200 mm, 0, 0]}
    features:
      bottom: {axis: [0, 0, -1], position: [0, 0, 0]}
  # A shelf 120 mm over the plate: the block still comes off upwards, but the gripper cannot
  # be 150 mm above its place.
  roof:
    mesh: roof.stl
    pose: {position: [0, 0, 160 mm]}
    fixed: true
tasks:
  place_block: {type: place, part: block.bottom, onto: plate.top}
cell:
  controller: sim
  tools:
    gripper: {kind: gripper}
