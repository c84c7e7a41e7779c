# The composed skills of tcc's standard library (seed 001 §II.A, Fig. 5): state machines
# whose states are atomic skills (spec/std/skills/atomic.yaml). A transition fires on an
# event of the state it leaves, may call functions (the gripper) and reconfigures the next
# state. Frames follow one convention: a part's `grasp` frame has z pointing away from the
# part (the gripper approaches along -z), and `tool` turns a grasp frame into the tool frame
# of the arm (tool z pointing into the part).
#
# Parameters marked `set: primary` come from the task (geometry, CAD frames, flow parameters)
# or are taught; the selection rules (spec/std/selection.yaml) say where each comes from.
#
# A state marked `transfer: true` moves through free space between two poses clear of the
# parts (above the part, above its place): tcc plans it around the cell as it is at that step
# (spec/motion.md). The moves into and out of contact stay straight lines.
tcc: 1

skills:
  grasp_and_insert:
    description: >-
      Pick a peg-like part and insert it into a hole with force control: pre-grasp, grasp, close, post-grasp,
      above the hole (`lift` higher, clear of the target), pre-hole, guarded approach, insertion with dither, release, retreat.
    keywords: [insert, peg, hole, force control, dither, tight fit]
    params:
      grasp: {type: pose, set: primary, description: "the part's grasp frame where the part starts"}
      placed_grasp: {type: pose, set: primary, description: "the grasp frame when the part is assembled"}
      direction: {type: vec3, set: primary, description: "assembly direction reversed (out of the hole), unit vector in the cell frame"}
      task_frame: {type: pose, set: primary, description: "the hole frame, z out of the hole"}
      insertion_length: {type: scalar, unit: m, set: primary}
      insertion_force: {type: scalar, unit: N, set: secondary, default: -20 N, min: -200 N, max: 0 N}
      dither_amplitude: {type: scalar, unit: N*m, set: secondary, default: 0.5 N*m, min: 0 N*m, max: 5 N*m}
      approach: {type: scalar, unit: m, set: secondary, default: 50 mm, min: 1 mm}
      lift: {type: scalar, unit: m, set: secondary, default: 100 mm}
      up: {type: vec3, set: internal, default: "[0, 0, 1]", description: "the cell's up direction (against gravity): the part is lifted along it"}
      contact_force: {type: scalar, unit: N, set: secondary, default: 10 N}
      speed: {type: scalar, unit: m/s, set: secondary, default: 0.25 m/s}
      approach_speed: {type: scalar, unit: m/s, set: secondary, default: 0.02 m/s}
      insert_timeout: {type: scalar, unit: s, set: secondary, default: 20 s}
      on_failure:
        type: string
        set: secondary
        default: open
        description: >-
          what the gripper does when the insertion ends without the part inserted (a jam, a force
          above the limit, an abort): open (the default: the part stays at the hole, which holds
          it, and the arm is free to move away) or close (keep holding it)
      back_off: {type: scalar, unit: m, set: secondary, default: 20 mm, min: 1 mm, max: 200 mm, description: "how far the insertion's exit handler takes the tool back along its axis, after the gripper, however the insertion ended"}
      tool: {type: pose, set: internal, default: "pose([0, 0, 0], [180 deg, 0, 0])"}
    states:
      pregrasp:
        call: move_cartesian
        transfer: true
        args: {goal: "pose(xyz(grasp) + up * approach, rpy(grasp)) * tool", speed: speed}
        exits: {reached: grasp, collision: failed, timeout: failed}
      grasp:
        call: move_cartesian
        args: {goal: "grasp * tool", speed: approach_speed}
        exits:
          reached: {to: postgrasp, calls: [{call: gripper, args: {action: close}}]}
          collision: failed
          timeout: failed
      postgrasp:
        call: move_cartesian
        args: {goal: "pose(xyz(grasp) + up * lift, rpy(grasp)) * tool", speed: speed}
        exits: {reached: above_hole, collision: failed, timeout: failed}
      above_hole: {call: move_cartesian, transfer: true, args: {goal: "pose(xyz(placed_grasp) + direction * (insertion_length + approach + lift), rpy(placed_grasp)) * tool", speed: speed}, exits: {reached: prehole, collision: failed, timeout: failed}}
      prehole:
        call: move_cartesian
        args: {goal: "pose(xyz(placed_grasp) + direction * (insertion_length + approach), rpy(placed_grasp)) * tool", speed: speed}
        exits: {reached: approach, collision: failed, timeout: failed}
      # To the hole's mouth (the peg's end at the hole's open end), not to the seated pose:
      # the insertion then travels insertion_length to seat it.
      approach:
        call: guarded_cartesian
        args:
          goal: "pose(xyz(placed_grasp) + direction * insertion_length, rpy(placed_grasp)) * tool"
          speed: approach_speed
          force_threshold: contact_force
        exits: {contact: insert, reached: insert, timeout: failed}
      # The exit handler runs however the insertion ends (force mode ends with it): the gripper
      # does what on_failure says; an inserted part is released on the way to retreat anyway.
      insert:
        call: cylinder_insert
        args:
          task_frame: task_frame
          insertion_force: insertion_force
          dither_amplitude: dither_amplitude
          insertion_length: insertion_length
          timeout: insert_timeout
        exit: [{call: gripper, args: {action: on_failure}}, {call: retract, args: {distance: back_off}}]
        exits:
          inserted: {to: retreat, calls: [{call: gripper, args: {action: open}}]}
          timeout: failed
          force_exceeded: failed
      retreat:
        call: move_cartesian
        args: {goal: "pose(xyz(placed_grasp) + direction * approach, rpy(placed_grasp)) * tool", speed: speed}
        exits: {reached: done, collision: failed, timeout: failed}
      done: {kind: final}
      failed: {kind: final, outcome: failure}

  grasp_and_place:
    description: >-
      Pick a part and put it onto another with a guarded approach (position control with a
      force monitor): for loose fits, where no process parameters are needed.
    keywords: [place, loose fit, guarded]
    params:
      grasp: {type: pose, set: primary}
      placed_grasp: {type: pose, set: primary}
      direction: {type: vec3, set: primary}
      approach: {type: scalar, unit: m, set: secondary, default: 50 mm}
      lift: {type: scalar, unit: m, set: secondary, default: 100 mm}
      up: {type: vec3, set: internal, default: "[0, 0, 1]", description: "the cell's up direction (against gravity): the part is lifted along it"}
      contact_force: {type: scalar, unit: N, set: secondary, default: 15 N}
      speed: {type: scalar, unit: m/s, set: secondary, default: 0.25 m/s}
      approach_speed: {type: scalar, unit: m/s, set: secondary, default: 0.02 m/s}
      tool: {type: pose, set: internal, default: "pose([0, 0, 0], [180 deg, 0, 0])"}
    states:
      pregrasp:
        call: move_cartesian
        transfer: true
        args: {goal: "pose(xyz(grasp) + up * approach, rpy(grasp)) * tool", speed: speed}
        exits: {reached: grasp, collision: failed, timeout: failed}
      grasp:
        call: move_cartesian
        args: {goal: "grasp * tool", speed: approach_speed}
        exits:
          reached: {to: postgrasp, calls: [{call: gripper, args: {action: close}}]}
          collision: failed
          timeout: failed
      postgrasp:
        call: move_cartesian
        args: {goal: "pose(xyz(grasp) + up * lift, rpy(grasp)) * tool", speed: speed}
        exits: {reached: above_place, collision: failed, timeout: failed}
      above_place: {call: move_cartesian, transfer: true, args: {goal: "pose(xyz(placed_grasp) + direction * (approach + lift), rpy(placed_grasp)) * tool", speed: speed}, exits: {reached: preplace, collision: failed, timeout: failed}}
      preplace:
        call: move_cartesian
        args: {goal: "pose(xyz(placed_grasp) + direction * approach, rpy(placed_grasp)) * tool", speed: speed}
        exits: {reached: place, collision: failed, timeout: failed}
      place:
        call: guarded_cartesian
        args: {goal: "placed_grasp * tool", speed: approach_speed, force_threshold: contact_force}
        exits:
          contact: {to: retreat, calls: [{call: gripper, args: {action: open}}]}
          reached: {to: retreat, calls: [{call: gripper, args: {action: open}}]}
          timeout: failed
      retreat:
        call: move_cartesian
        args: {goal: "pose(xyz(placed_grasp) + direction * approach, rpy(placed_grasp)) * tool", speed: speed}
        exits: {reached: done, collision: failed, timeout: failed}
      done: {kind: final}
      failed: {kind: final, outcome: failure}

  pick_and_place:
    description: Pick a part from a pick frame and put it at a place frame (frames may come from recognition).
    keywords: [pick, place, transport, kitting]
    params:
      pick_frame: {type: pose, set: primary, description: "where the part is"}
      place_frame: {type: pose, set: primary, description: "where the part goes"}
      grasp_offset: {type: pose, set: secondary, default: "pose([0, 0, 0])", description: "grasp frame in the part frame"}
      approach: {type: scalar, unit: m, set: secondary, default: 50 mm}
      speed: {type: scalar, unit: m/s, set: secondary, default: 0.25 m/s}
      approach_speed: {type: scalar, unit: m/s, set: secondary, default: 0.05 m/s}
      contact_force: {type: scalar, unit: N, set: secondary, default: 15 N}
      hand: {type: int, set: secondary, default: 0, description: "which arm (0 = left, 1 = right)"}
      tool: {type: pose, set: internal, default: "pose([0, 0, 0], [180 deg, 0, 0])"}
    states:
      pregrasp:
        call: move_cartesian
        transfer: true
        args: {goal: "along_z(pick_frame * grasp_offset, approach) * tool", speed: speed}
        exits: {reached: grasp, collision: failed, timeout: failed}
      grasp:
        call: move_cartesian
        args: {goal: "pick_frame * grasp_offset * tool", speed: approach_speed}
        exits:
          reached: {to: lift, calls: [{call: gripper, args: {action: close}}]}
          collision: failed
          timeout: failed
      lift:
        call: move_cartesian
        args: {goal: "along_z(pick_frame * grasp_offset, approach) * tool", speed: speed}
        exits: {reached: preplace, collision: failed, timeout: failed}
      preplace:
        call: move_cartesian
        transfer: true
        args: {goal: "along_z(place_frame * grasp_offset, approach) * tool", speed: speed}
        exits: {reached: place, collision: failed, timeout: failed}
      place:
        call: guarded_cartesian
        args: {goal: "place_frame * grasp_offset * tool", speed: approach_speed, force_threshold: contact_force}
        exits:
          contact: {to: retreat, calls: [{call: gripper, args: {action: open}}]}
          reached: {to: retreat, calls: [{call: gripper, args: {action: open}}]}
          timeout: failed
      retreat:
        call: move_cartesian
        args: {goal: "along_z(place_frame * grasp_offset, approach) * tool", speed: speed}
        exits: {reached: done, collision: failed, timeout: failed}
      done: {kind: final}
      failed: {kind: final, outcome: failure}

  screw:
    description: >-
      Fasten a screw with a screwdriver (seed 004's screwing skill): approach the hole, drive until the tightening
      torque (from the screw size through iso_metric_screws), retract. A timeout asks the operator (continue, repeat, abort).
    keywords: [screw, fasten, torque, screwdriver]
    params:
      task_frame: {type: pose, set: primary, description: "the screw hole's frame, z out of the hole"}
      screw: {type: string, set: primary, description: "ISO metric size, e.g. M4"}
      torque: {type: scalar, unit: N*m, set: secondary, derive: {table: iso_metric_screws, key: screw}}
      speed_rpm: {type: scalar, unit: rad/s, set: secondary, derive: {table: iso_metric_screws, key: screw, column: speed}}
      timeout: {type: scalar, unit: s, set: secondary, derive: {table: iso_metric_screws, key: screw}}
      approach: {type: scalar, unit: m, set: secondary, default: 30 mm}
      speed: {type: scalar, unit: m/s, set: secondary, default: 0.1 m/s}
      tool: {type: pose, set: internal, default: "pose([0, 0, 0], [180 deg, 0, 0])"}
    states:
      approach:
        call: move_cartesian
        transfer: true
        args: {goal: "along_z(task_frame, approach) * tool", speed: speed}
        exits: {reached: engage, collision: failed, timeout: failed}
      engage:
        call: guarded_cartesian
        args: {goal: "task_frame * tool", speed: "0.01 m/s", force_threshold: "5 N"}
        exits: {contact: drive, reached: drive, timeout: failed}
      drive:
        call: screw_in
        args: {task_frame: task_frame, torque: torque, speed: speed_rpm, timeout: timeout}
        # However the drive ends, the bit lets go of the screw and comes off its head.
        exit: [{call: retract, args: {distance: 5 mm}}]
        exits: {tightened: retract, timeout: ask}
      # Seed 004: a timeout asks the operator; repeat drives again (a new timeout), continue
      # takes the screw as it is, abort fails the task. Unattended (tcc-run --auto) it aborts:
      # a screw that never tightened is no success.
      ask:
        call: wait_user
        args: {message: "the screw did not tighten in time: continue, repeat or abort?"}
        exits: {continue: retract, repeat: drive, abort: failed}
      retract:
        call: move_cartesian
        args: {goal: "along_z(task_frame, approach) * tool", speed: speed}
        exits: {reached: done, collision: failed, timeout: failed}
      done: {kind: final}
      failed: {kind: final, outcome: failure}

  press:
    description: "Press a part down with a moderate force (seed 000: the airplane's main wing)."
    keywords: [press, push, fit]
    params:
      task_frame: {type: pose, set: primary}
      force: {type: scalar, unit: N, set: primary, min: 0 N, max: 200 N}
      approach: {type: scalar, unit: m, set: secondary, default: 30 mm}
      speed: {type: scalar, unit: m/s, set: secondary, default: 0.1 m/s}
      tool: {type: pose, set: internal, default: "pose([0, 0, 0], [180 deg, 0, 0])"}
    states:
      approach:
        call: move_cartesian
        transfer: true
        args: {goal: "along_z(task_frame, approach) * tool", speed: speed}
        exits:
          reached: {to: push, calls: [{call: gripper, args: {action: close}}]}
          collision: failed
          timeout: failed
      push:
        call: press
        args: {task_frame: task_frame, force: force}
        # However the push ends, the tool comes off the part.
        exit: [{call: retract, args: {distance: 5 mm}}]
        exits: {pressed: retract, timeout: failed}
      retract:
        call: move_cartesian
        args: {goal: "along_z(task_frame, approach) * tool", speed: speed}
        exits: {reached: done, collision: failed, timeout: failed}
      done: {kind: final}
      failed: {kind: final, outcome: failure}

  hold:
    description: Grasp a part and keep holding it (the other hand fixes a part that would move).
    keywords: [hold, fixture, second hand]
    params:
      grasp: {type: pose, set: primary}
      approach: {type: scalar, unit: m, set: secondary, default: 50 mm}
      speed: {type: scalar, unit: m/s, set: secondary, default: 0.2 m/s}
      hand: {type: int, set: secondary, default: 1}
      tool: {type: pose, set: internal, default: "pose([0, 0, 0], [180 deg, 0, 0])"}
    states:
      approach:
        call: move_cartesian
        transfer: true
        args: {goal: "along_z(grasp, approach) * tool", speed: speed}
        exits: {reached: grasp, collision: failed, timeout: failed}
      grasp:
        call: move_cartesian
        args: {goal: "grasp * tool", speed: "0.02 m/s"}
        exits:
          reached: {to: done, calls: [{call: gripper, args: {action: close}}]}
          collision: failed
          timeout: failed
      done: {kind: final}
      failed: {kind: final, outcome: failure}

  recognize_part:
    description: Find a part with a sensor and write its pose into `result`.
    keywords: [recognition, vision, localization]
    params:
      part: {type: string, set: primary}
      result: {type: pose, output: true}
    states:
      look:
        call: recognize
        args: {part: part, result: result}
        exits: {found: done, not_found: failed}
      done: {kind: final}
      failed: {kind: final, outcome: failure}

  change_tool:
    description: Mount a tool from its station (the screwdriver for screwing).
    keywords: [tool change, screwdriver]
    params:
      tool: {type: string, set: primary}
      station: {type: pose, set: primary}
    states:
      change:
        call: tool_change
        args: {tool: tool, station: station}
        exits: {done: done, failed: failed}
      done: {kind: final}
      failed: {kind: final, outcome: failure}

  release:
    description: Open the gripper and move away (ends a hold).
    keywords: [release, open]
    params:
      retreat: {type: pose, set: primary, description: "where the tool goes after opening"}
      speed: {type: scalar, unit: m/s, set: secondary, default: 0.2 m/s}
    states:
      open:
        call: gripper
        args: {action: open}
        exits: {done: away, failed: failed}
      away:
        call: move_cartesian
        args: {goal: retreat, speed: speed}
        exits: {reached: done, collision: failed, timeout: failed}
      done: {kind: final}
      failed: {kind: final, outcome: failure}
