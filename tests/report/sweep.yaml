# A small sweep for the report's browser test (tests/report/CMakeLists.txt): a numeric axis (the leaf area
# index) and a categorical one (the soil's reflectance, a list per band: quoted values in brf.csv).
seed: 5
bands:
  - {name: red, nm: 671}
  - {name: nir, nm: 867}
materials:
  leaf: {reflectance: [0.07, 0.51], transmittance: [0.03, 0.43]}
  soil: {reflectance: [0.19, 0.56]}
scene:
  tile: [1, 1]
  random_leaves: {lai: 1, shape: disc, size: 0.06, layer: [0.3, 1.0], seed: 2}
  ground: {facet: 0.25}
sun: {zenith: 30, azimuth: 180}
radiosity: {rays_per_side: 32}
sensor: {zenith: {from: -60, to: 60, step: 30}, rays: 1024}
sweep:
  scene.random_leaves.lai: [0.5, 1, 2]
  materials.soil.reflectance: [[0.1, 0.3], [0.25, 0.6]]
