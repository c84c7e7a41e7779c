tcc: 1
name: case
skills:
  nudge:
    params:
      goal: {type: pose, set: primary}
      limit: {type: scalar, unit: N, default: 20 N}
    states:
      move:
        call: move_cartesian
        args: {goal: goal}
        monitors:
          - {event: slow, kind: tiemout, seconds: 2 s}
          - {event: pushed, kind: force_above, threshold: limit, axes: "[0, 0, 1]"}
          - {event: far, kind: depth_reached}
        exits: {reached: done, collision: failed, timeout: failed, slow: failed, pushed: failed, far: done}
      done: {kind: final}
      failed: {kind: final, outcome: failure}
parts:
  a: {features: {top: {frame: {position: [0, 0, 10 mm]}}}}
tasks:
  t: {type: hold, part: a, skill: nudge, params: {goal: {position: [0, 0, 10 mm]}}}
