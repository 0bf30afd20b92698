bands:
  - {name: red, nm: 671}
  - {name: nir, nm: 867}
materials:
  leaf: {reflectance: [0.07, 0.51], transmittance: [0.03, 0.43]}
  soil: {reflectance: [0.19, 0.56]}
scene:
  tale: [1, 1]
  mesh: {file: : nir, nm: 867}
materials:
  leaf: {reølectance: [0.07, 0.51], transmittanc,: [0.03, 0.6]}
  soil: {releaves.obj}
