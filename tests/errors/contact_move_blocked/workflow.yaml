tcc: 1
name: case
parts:
  plate:
    mesh: plate.stl
    fixed: true
    features:
      spot: {axis: [0, 0, 1], position: [0, 0, 10 mm]}
  left_pillar:
    mesh: pillar.stl
    fixed: true
    pose: {position: [-80 mm, 0, 10 mm]}
    features:
      top: {axis: [0, 0, 1], position: [0, 0, 120 mm]}
  right_pillar: {mesh: pillar.stl, fixed: true, pose: {position: [80 mm, 0, 10 mm]}}
  bridge:
    mesh: bridge.stl
    pose: {position: [0, 0, 130 mm]}
    start: {position: [0, 250 mm, 0]}
    features:
      bottom: {axis: [0, 0, -1], position: [0, 0, 0]}
  block:
    mesh: block.stl
    pose: {position: [0, 0, 10 mm]}
    start: {position: [0, -250 mm, 0]}
    features:
      bottom: {axis: [0, 0, -1], position: [0, 0, 0]}
tasks:
  lay_bridge: {type: place, part: bridge.bottom, onto: left_pillar.top}
  set_block: {type: place, part: block.bottom, onto: plate.spot}
# The bridge first: the block's way down to its place, under the bridge, is closed.
workflow:
  nodes:
    begin: {kind: initial, next: bridge}
    bridge: {task: lay_bridge, next: block}
    block: {task: set_block, next: end}
    end: {kind: final}
cell:
  controller: sim
  tools:
    gripper: {kind: gripper}
