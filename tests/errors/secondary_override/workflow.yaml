tcc: 1
name: case
skills:
  nudge:
    params:
      goal: {type: pose, set: primary}
      speed: {type: scalar, unit: m/s, default: 0.1 m/s, min: 0.01 m/s, max: 0.5 m/s}
      depth: {type: scalar, unit: m, set: internal, default: 5 mm}
    states:
      move:
        call: move_cartesian
        args: {goal: "along_z(goal, depth)", speed: speed}
        exits: {reached: done, collision: failed, timeout: failed}
      done: {kind: final}
      failed: {kind: final, outcome: failure}
parts:
  a: {features: {top: {frame: {position: [0, 0, 10 mm]}}}}
tasks:
  t: {type: hold, part: a, skill: nudge, params: {goal: {position: [0, 0, 10 mm]}, speed: 0.2 m/s}}
# The goal's tool points up: the work surface is far under the gripper.
cell: {table: {height: -500 mm}}
