tcc: 1
name: case
skills:
  push_down:
    params:
      task_frame: {type: pose, set: primary}
    states:
      push:
        call: press
        transfer: true
        args: {task_frame: task_frame, force: 10 N}
        exits: {pressed: done, timeout: failed}
      done: {kind: final}
      failed: {kind: final, outcome: failure}
parts:
  base: {fixed: true, features: {top: {frame: {position: [0, 0, 10 mm]}}}}
  a: {features: {bottom: {frame: {position: [0, 0, 0]}}}}
tasks:
  t: {type: press, part: a.bottom, onto: base.top, skill: push_down, params: {task_frame: {position: [0, 0, 10 mm]}}}
