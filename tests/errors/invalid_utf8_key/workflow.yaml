tcc: 1
name: case
parts:
  blÿck: {cad: block.json}
