tcc: 1
name: case
# A master that is not a name is one error, reported once.
parts:
  s1: {master: [screw]}
model_masters:
  screw: {frames: {tip: {position: [0, 0, 0]}}}
