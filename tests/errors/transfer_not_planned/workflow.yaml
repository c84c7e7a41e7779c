tcc: 1
name: case
parts:
  base:
    fixed: true
    features:
      slot: {frame: {position: [0, 0, 20 mm]}}
  part: {start: {position: [200 mm, 0, 0]}}
tasks:
  find: {type: recognize, part: part, skill: recognize_part, params: {part: part}}
  put: {type: pick_and_place, part: part, onto: base.slot, skill: pick_and_place}
workflow:
  params:
    seen: {type: pose}   # where the camera finds the part, known only while the program runs
  nodes:
    begin: {kind: initial, next: find}
    find: {task: find, bind: {result: seen}, next: put}
    put: {task: put, bind: {pick_frame: seen, place_frame: base.slot}, next: end}
    end: {kind: final}
