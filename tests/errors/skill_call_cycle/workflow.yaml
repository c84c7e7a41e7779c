tcc: 1
name: case
skills:
  approach:
    params:
      goal: {type: pose, set: primary}
    states:
      move:
        call: move_cartesian
        args: {goal: goal}
        exits: {reached: again, collision: failed, timeout: failed}
      # approach calls retry, which calls approach: a block cannot contain itself.
      again:
        call: retry
        args: {target: goal}
        exits: {success: done, failure: failed}
      done: {kind: final}
      failed: {kind: final, outcome: failure}
  retry:
    params:
      target: {type: pose, set: primary}
    states:
      go:
        call: approach
        args: {goal: target}
        exits: {success: done, failure: failed}
      done: {kind: final}
      failed: {kind: final, outcome: failure}
parts:
  a: {features: {top: {frame: {position: [0, 0, 10 mm]}}}}
tasks:
  t: {type: hold, part: a, skill: approach, params: {goal: {position: [0, 0, 10 mm]}}}
