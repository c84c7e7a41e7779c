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
  # A thin bar across the way down, between where the block is held over its place (150 mm
  # up) and where its guarded approach starts (50 mm up): both are clear, the way between not.
  bar:
    mesh: bar.stl
    pose: {position: [0, 0, 96 mm]}
    fixed: true
tasks:
  place_block: {type: place, part: block.bottom, onto: plate.top}
cell:
  controller: sim
  tools:
    gripper: {kind: gripper}
