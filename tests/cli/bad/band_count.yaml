# A bad input for the command-line tests (tests/cli/CMakeLists.txt, docs/reliability.md).
bands:
  - {name: red, nm: 671}
  - {name: nir, nm: 867}
materials:
  soil: {reflectance: [0.19, 0.56, 0.3]}
  leaf: {reflectance: [0.07, 0.51], transmittance: [0.03, 0.43]}
scene:
  tile: [1, 1]
  random_leaves: {count: 10, size: 0.05, layer: [0.3, 1.0]}
  ground: {facet: 0.5}
sun: {zenith: 30, azimuth: 180}
sensor: {zenith: {from: -60, to: 60, step: 30}, rays: 64}
