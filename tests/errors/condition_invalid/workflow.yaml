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
        preconditions:
          - {condition: "norm(xyz(tcp) - xyz(goal))", outcome: too_far}
        postconditions:
          - {condition: "holding == \"a\"", outcome: dropped, after: [reach]}
        exits: {reached: done, collision: failed, timeout: failed, too_far: failed, dropped: failed}
      done: {kind: final}
      failed: {kind: final, outcome: failure}
parts:
  a: {features: {top: {frame: {position: [0, 0, 10 mm]}}}}
tasks:
  t: {type: hold, part: a, skill: nudge, params: {goal: {position: [0, 0, 10 mm]}}}
