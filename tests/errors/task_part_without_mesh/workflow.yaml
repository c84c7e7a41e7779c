tcc: 1
name: case
parts:
  plate:
    fixed: true
    features:
      hole: {axis: [0, 0, -1], radius: 5.05 mm, center: [0, 0, 10 mm], parameterrange: [0, 6.283185, 0, 8 mm]}
  peg:
    features:
      shaft: {axis: [0, 0, 1], radius: 5 mm, center: [0, 0, 0], parameterrange: [0, 6.283185, 0, 20 mm]}
tasks:
  insert_peg: {type: insert, peg: peg.shaft, hole: plate.hole}
# The peg goes in from below: the work surface is far under it.
cell: {table: {height: -500 mm}}
