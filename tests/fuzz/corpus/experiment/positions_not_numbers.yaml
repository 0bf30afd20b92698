bands:
  - {name: red, nm: 671}
  - {name: nir, nm: 867}
materials:
  leaf: {reflectance: [0.07, 0.51], transmittance: [0.03, 0.43]}
  soil: {reflectance: [0.19, 0.56]}
scene:
  tile: [1, 1]
  plants:
    - {model: grass, positions: [[0, x], [0.2]]}
