tcc: 1
name: case
skills:
  check:
    params:
      goal: {type: pose, set: primary}
    states:
      move:
        call: move_cartesian
        args: {goal: goal}
        default: continue
        exits: {reached: ask, collision: failed, timeout: failed}
      # 'repeat' has no exit here, so it is not a choice of this dialog.
      ask:
        call: wait_user
        args: {message: "did the part seat?"}
        default: repeat
        exits: {continue: done, abort: failed}
      done: {kind: final}
      failed: {kind: final, outcome: failure}
parts:
  a: {features: {top: {frame: {position: [0, 0, 10 mm]}}}}
tasks:
  t: {type: hold, part: a, skill: check, params: {goal: {position: [0, 0, 10 mm]}}}
