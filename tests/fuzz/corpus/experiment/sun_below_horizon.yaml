bands:
  - {name: red, nm: 671}
  - {name: nir, nm: 867}
materials:
  leaf: {reflectance: [0.07, 0.51], transmittance: [0.03, 0.43]}
  soil: {reflectance: [0.19, 0.56]}
scene:
  tile: [1, 1]
  random_leaves: {count: 20, shape: disc, size: 0.1, layer: [0.5, 1.0], seed: 3}
  ground: {facet: 0.25}
sun: {zenith: 95}
