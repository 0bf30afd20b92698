# A bad input for the command-line tests (tests/cli/CMakeLists.txt, docs/reliability.md).
bands: [{name: red, nm: 671}]
materials:
  soil: {reflectance: [0.2]}
  leaf: {reflectance: [0.07], transmittance: [0.03]}
scene:
  tile: [1, 1]
  random_leaves: {count: 10, size: 0.05, layer: [0.3, 1.0]}
  ground: {facet: 0.5}
sun: {zenith: 30, azimuth: 180}
sensor: {rays: 64, views: [{zenith: 10, azimuth: 45}, {zenith: 10, azimuth: 45}]}
