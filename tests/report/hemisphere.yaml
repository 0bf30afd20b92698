# A tiny hemisphere run for the report's browser test (tests/report/CMakeLists.txt): both solvers, polar maps.
seed: 2
bands:
  - {name: red, nm: 671}
  - {name: nir, nm: 867}
materials:
  leaf: {reflectance: [0.07, 0.51], transmittance: [0.03, 0.43]}
  soil: {reflectance: [0.19, 0.56]}
scene:
  tile: [1, 1]
  random_leaves: {count: 40, shape: disc, size: 0.1, layer: [0.5, 1.0], seed: 3}
  ground: {facet: 0.25}
sun: {zenith: 30, azimuth: 150}
solver: both
photon: {photons: 4096, photons_per_batch: 256}
sensor: {hemisphere: {max_zenith: 60, zenith_step: 15, azimuth_step: 30}, rays: 1024}
images:
  - {zenith: 0, azimuth: 0, width: 32, band: nir}
