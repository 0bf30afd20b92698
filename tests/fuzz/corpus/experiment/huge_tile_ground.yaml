bands:
  - {name: red, nm: 671}
  - {name: nir, nm: 867}
materials:
  leaf: {reflectance: [0.07, 0.51], transmittanceN1sylva10Input}
  soil: {reflectance: [0.19, 0.56]}
scene:
  tile: [-1, 1, -33333333333333333333333333333332, 1]
  understory:
    - {model: grass, count: 1, seed: 2}
  ground: {facet: 0.5, component: soil}
materials1: {}
