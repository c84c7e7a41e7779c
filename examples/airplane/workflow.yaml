# yaml-language-server: $schema=../../spec/schema/workflow.schema.json
#
# Seed 000's YCB airplane, authored by the project: the main wing is recognised (its pose is a
# flow parameter written at run time), picked and put onto the body's wing seat while the other
# hand holds the body, pressed down with a moderate force, and fixed with two screws, both
# instances of one model master, through a sub-workflow used twice. Screw torque and the
# screw grasp are shared through flow parameters; the hand is a flow parameter too. The meshes
# are made by examples/generate.py; the feature frames are given inline (no CAD export).
tcc: 1
name: airplane
description: YCB toy airplane, main wing and two screws (seed 000)

model_masters:
  screw:
    file: meshes/screw.stl
    frames:
      tip: {position: [0, 0, 0]}
      grasp: {position: [0, 0, 17 mm]}
      head: {position: [0, 0, 19 mm]}

parts:
  body:
    mesh: meshes/body.stl
    features:
      wing_frame: {type: plane, axis: [0, 0, 1], position: [0, 0, 40 mm], frame: {position: [0, 0, 40 mm], rpy: [0, 0, 90 deg]}}
      wing_hole: {type: cylinder, axis: [0, 0, 1], radius: 2.1 mm, center: [0, 0, 25 mm], frame: {position: [0, 0, 40 mm]}}
      rear_hole: {type: cylinder, axis: [0, 0, 1], radius: 2.1 mm, center: [-80 mm, 0, 25 mm], frame: {position: [-80 mm, 0, 40 mm]}}
      grasp: {frame: {position: [70 mm, 0, 40 mm]}}
  wing:
    mesh: meshes/wing.stl
    pose: {position: [0, 0, 40 mm], rpy: [0, 0, 90 deg]}
    start: {position: [0, 250 mm, 0]}
    features:
      bottom: {type: plane, axis: [0, 0, -1], position: [0, 0, 0]}
      hole1: {type: cylinder, axis: [0, 0, 1], radius: 2.25 mm, center: [0, 0, 0], frame: {position: [0, 0, 6 mm]}}
      grasp: {frame: {position: [40 mm, 0, 6 mm]}}
  # Seated: the head (7 x 3 mm over a 16 mm shank) on the wing's top face (46 mm), and on the
  # body's top face (40 mm) at the rear.
  screw1:
    master: screw
    start: {position: [150 mm, 200 mm, 0]}
    pose: {position: [0, 0, 30 mm]}
  screw2:
    master: screw
    start: {position: [180 mm, 200 mm, 0]}
    pose: {position: [-80 mm, 0, 24 mm]}

tasks:
  recognize_wing: {type: recognize, part: wing, skill: recognize_part, params: {part: wing}}
  hold_body: {type: hold, part: body, skill: hold}
  place_wing: {type: pick_and_place, part: wing, onto: body.wing_frame, skill: pick_and_place}
  press_wing: {type: press, part: wing, onto: body.wing_frame, skill: press, params: {force: 15 N}}
  get_driver: {type: tool_change, tool: driver, skill: change_tool, params: {tool: driver}}
  release_body: {type: hold, part: body, skill: release}

workflow:
  params:
    wing_pose: {type: pose}                                     # written by the recognition
    hand: {type: int, value: 0}                                 # the hand that assembles
    other_hand: {type: int, value: 1}                           # the hand that holds the body
    screw_torque: {type: scalar, unit: N*m, value: 0.3 N*m}     # both screws (plastic parts)
    screw_grasp: {type: pose, value: {position: [0, 0, 17 mm]}} # both screws
    driver_station: {type: pose, value: {position: [300 mm, 0, 0]}}
    away: {type: pose, value: {position: [150 mm, 0, 150 mm], rpy: [180 deg, 0, 0]}}
  models:
    body: {part: body}
    wing: {part: wing}
    screw1: {part: screw1}
    screw2: {part: screw2}
  nodes:
    begin: {kind: initial, next: recognize}
    recognize: {task: recognize_wing, bind: {result: wing_pose}, next: hold}
    hold: {task: hold_body, bind: {grasp: body.grasp, hand: other_hand}, next: place}
    place:
      task: place_wing
      bind: {pick_frame: wing_pose, place_frame: body.wing_frame, hand: hand}
      next: press
    press: {task: press_wing, bind: {task_frame: body.wing_frame}, next: driver}
    driver: {task: get_driver, bind: {station: driver_station}, next: screw_a}
    screw_a:
      workflow: assemble_screw
      models: {screw: screw1}
      bind: {hole: wing.hole1, torque: screw_torque, grasp: screw_grasp}
      next: screw_b
    screw_b:
      workflow: assemble_screw
      models: {screw: screw2}
      bind: {hole: body.rear_hole, torque: screw_torque, grasp: screw_grasp}
      next: release
    release: {task: release_body, bind: {retreat: away}, next: end}
    end: {kind: final}

workflows:
  assemble_screw:
    description: Pick a screw, put it into its hole and fasten it.
    params:
      hole: {type: pose}
      torque: {type: scalar, unit: N*m}
      grasp: {type: pose}
    models:
      screw: {master: screw}
    nodes:
      begin: {kind: initial, next: pick}
      pick:
        skill: pick_and_place
        bind: {pick_frame: screw.origin, place_frame: hole, grasp_offset: grasp}
        next: fasten
      fasten:
        skill: screw
        bind: {task_frame: hole, torque: torque}
        params: {screw: M4}
        next: end
      end: {kind: final}

cell:
  controller: sim
  tools:
    gripper: {kind: gripper}
    driver: {kind: screwdriver, station: {position: [300 mm, 0, 0]}}
  agents:
    # A UR5e on the bench in front of the fixture: every target within 630 mm of its base.
    robot: {kind: robot, model: UR5e, base: {position: [0, -400 mm, 0]}}
