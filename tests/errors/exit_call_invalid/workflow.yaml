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
        # An exit handler ends the state whatever happened: it may not move the arm.
        exit:
          - {call: move_cartesian, args: {goal: goal}}
          - {call: gripper, args: {action: release}}
          - {call: gripper, args: {width: 40 mm}}
        exits: {reached: done, collision: failed, timeout: failed}
      done: {kind: final}
      failed: {kind: final, outcome: failure}
parts:
  a: {features: {top: {frame: {position: [0, 0, 10 mm]}}}}
tasks:
  t: {type: hold, part: a, skill: nudge, params: {goal: {position: [0, 0, 10 mm]}}}
