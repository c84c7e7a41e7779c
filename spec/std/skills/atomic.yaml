# The atomic skills of tcc's standard library: controller-level behaviours with their
# configuration, the events their monitors raise, and their inputs and outputs. A controller
# profile lists which of them it runs (spec/std/profiles/); tcc-run implements all of them in
# simulation (spec/bundle.md "Atomic skills the runner implements"). SI units throughout.
tcc: 1

atomic_skills:
  move_cartesian:
    description: Move the tool frame to a goal pose in a straight line, with speed and acceleration limits.
    params:
      goal: {type: pose, set: primary, description: "tool-frame goal in the cell frame"}
      speed: {type: scalar, unit: m/s, default: 0.25 m/s, min: 0.001 m/s, max: 1 m/s}
      acceleration: {type: scalar, unit: m/s^2, default: 1.2 m/s^2, min: 0.01 m/s^2, max: 5 m/s^2}
      tolerance: {type: scalar, unit: m, default: 0.1 mm, set: internal}
      timeout: {type: scalar, unit: s, default: 30 s, min: 0.1 s}
    events: [reached, collision, timeout]
    monitors:
      - {event: reached, kind: reached, tolerance: tolerance}
      - {event: collision, kind: collision}
      - {event: timeout, kind: timeout, seconds: timeout}
    inputs: [tool_pose]
    outputs: [tool_pose]

  guarded_cartesian:
    description: Move towards a goal until the measured force exceeds a threshold (a guarded move).
    params:
      goal: {type: pose, set: primary}
      speed: {type: scalar, unit: m/s, default: 0.02 m/s, min: 0.001 m/s, max: 0.25 m/s}
      acceleration: {type: scalar, unit: m/s^2, default: 0.5 m/s^2, set: secondary}
      force_threshold: {type: scalar, unit: N, default: 10 N, min: 0.5 N, max: 150 N}
      axis: {type: vec3, default: "[0, 0, 1]", set: secondary, description: "force axis in the tool frame"}
      timeout: {type: scalar, unit: s, default: 30 s}
    events: [contact, reached, timeout]
    monitors:
      - {event: contact, kind: force_above, threshold: force_threshold, axis: axis}
      - {event: reached, kind: reached, tolerance: "0.1 mm"}
      - {event: timeout, kind: timeout, seconds: timeout}
    inputs: [wrench, tool_pose]
    outputs: [tool_pose]

  cylinder_insert:
    description: >-
      Force-controlled insertion along the task frame's z axis (seed 001): a force set-point
      along z, zero force and torque on the other axes, dither torques about x and y.
    params:
      task_frame: {type: pose, set: primary, description: "the hole's frame, z pointing out of the hole"}
      insertion_force: {type: scalar, unit: N, set: secondary, default: -20 N, min: -200 N, max: 0 N}
      dither_amplitude: {type: scalar, unit: N*m, set: secondary, default: 0.5 N*m, min: 0 N*m, max: 5 N*m}
      dither_frequency: {type: scalar, unit: Hz, set: internal, default: 2 Hz}
      insertion_length: {type: scalar, unit: m, set: primary, min: 0 m}
      damping: {type: scalar, unit: m/s/N, set: internal, default: 0.002 m/s/N}
      timeout: {type: scalar, unit: s, default: 20 s}
    events: [inserted, timeout, force_exceeded]
    # `inserted` is the skill's own end: from the hole's mouth (where grasp_and_insert's
    # approach ends), seated against what stops the part (a blind hole's bottom, a collar, a
    # shoulder) within 1 mm of the length, the measured force within 5% of the set-point for
    # 0.1 s (seed 001 Fig. 7's plateau); or 0.5 mm past the length with nothing stopping it.
    monitors:
      - {event: force_exceeded, kind: force_above, threshold: "4 * abs(insertion_force)", axis: "[0, 0, 1]"}
      - {event: timeout, kind: timeout, seconds: timeout}
    inputs: [wrench, tool_pose]
    outputs: [wrench]

  screw_in:
    description: Drive a screw until the tightening torque is reached.
    params:
      task_frame: {type: pose, set: primary}
      torque: {type: scalar, unit: N*m, set: secondary, default: 1 N*m, min: 0.01 N*m, max: 50 N*m}
      speed: {type: scalar, unit: rad/s, set: secondary, default: 20 rad/s}
      timeout: {type: scalar, unit: s, default: 10 s}
    events: [tightened, timeout]
    monitors:
      - {event: tightened, kind: torque_above, threshold: torque, axis: "[0, 0, 1]"}
      - {event: timeout, kind: timeout, seconds: timeout}
    inputs: [wrench]

  press:
    description: Press along the task frame's z axis with a force until it is reached.
    params:
      task_frame: {type: pose, set: primary}
      force: {type: scalar, unit: N, set: primary, min: 0 N, max: 200 N}
      timeout: {type: scalar, unit: s, default: 10 s}
    events: [pressed, timeout]
    monitors:
      - {event: pressed, kind: force_above, threshold: force, axis: "[0, 0, 1]"}
      - {event: timeout, kind: timeout, seconds: timeout}
    inputs: [wrench]

  gripper:
    description: Open or close the gripper.
    params:
      action: {type: string, set: primary, description: "open or close"}
      width: {type: scalar, unit: m, default: 0.085 m, set: secondary}
      force: {type: scalar, unit: N, default: 40 N, set: secondary}
    events: [done, failed]
    monitors:
      - {event: done, kind: gripper, state: action}
      - {event: failed, kind: gripper, state: "\"failed\""}

  tool_change:
    description: Put the current tool into its station and take another.
    params:
      tool: {type: string, set: primary}
      station: {type: pose, set: primary}
    events: [done, failed]
    monitors:
      - {event: done, kind: done}
      - {event: failed, kind: failed}

  wait_user:
    description: >-
      Ask the operator: continue, repeat or abort (seed 004's user dialog). The state offers the
      answers it has an exit for, and abort; `tcc-run --auto` gives the state's `default`
      (abort unless the skill says otherwise).
    params:
      message: {type: string, set: primary}
    events: [continue, repeat, abort]
    monitors:
      - {event: continue, kind: answer, answer: "\"continue\""}
      - {event: repeat, kind: answer, answer: "\"repeat\""}
      - {event: abort, kind: answer, answer: "\"abort\""}

  recognize:
    description: Find a part with a sensor; writes its pose to `result`.
    params:
      part: {type: string, set: primary}
      result: {type: pose, output: true}
      noise: {type: scalar, unit: m, default: 0 m, set: internal, description: "simulated position noise (standard deviation)"}
    events: [found, not_found]
    monitors:
      - {event: found, kind: done}
      - {event: not_found, kind: failed}
    inputs: [image]
    outputs: [result]
