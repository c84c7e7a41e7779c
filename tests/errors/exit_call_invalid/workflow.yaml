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
        # An exit handler ends the state whatever happened: it opens or closes the gripper and
        # retracts along the tool's axis, nothing else.
        exit:
          - {call: move_cartesian, args: {goal: goal}}
          - {call: gripper, args: {action: release}}
          - {call: gripper, args: {width: 40 mm}}
          - {call: retract, args: {distance: 2 s}}
          - {call: retract, args: {speed: 0.1 m/s}}
        exits: {reached: done, collision: failed, timeout: failed}
      done: {kind: final}
      failed: {kind: final, outcome: failure}
parts:
  a: {features: {top: {frame: {position: [0, 0, 10 mm]}}}}
tasks:
  t: {type: hold, part: a, skill: nudge, params: {goal: {position: [0, 0, 10 mm]}}}
