tcc: 1
name: case
parts:
  block: {cad: block.json}
