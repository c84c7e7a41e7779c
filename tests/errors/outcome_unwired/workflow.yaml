tcc: 1
name: case
skills:
  nudge:
    params:
      goal: {type: pose, set: primary}
    states:
      move:
        call: move_cartesian
        args: {goal: goal}
        # 'slipped' has no exit: when it fires, the skill ends on it (a failure of the task).
        monitors: [{event: slipped, kind: gripper, state: open}]
        exits: {reached: done, collision: failed, timeout: failed}
      done: {kind: final}
      failed: {kind: final, outcome: failure}
parts:
  a: {features: {top: {frame: {position: [0, 0, 10 mm]}}}}
tasks:
  t: {type: hold, part: a, skill: nudge, params: {goal: {position: [300 mm, 0, 300 mm], rpy: [180 deg, 0, 0]}}}
