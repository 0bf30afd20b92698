# A run long enough to be stopped in the middle (mpi_test.py kill, sigint): some 1.7 x 10^8 shadow rays for
# the sunlit fractions of 20,000 leaves, a minute or more on one thread even split over 2 ranks. Not meant to
# finish.
bands:
  - {name: red, nm: 671}
  - {name: nir, nm: 867}
materials:
  leaf: {reflectance: [0.07, 0.51], transmittance: [0.03, 0.43]}
  soil: {reflectance: [0.19, 0.56]}
scene:
  tile: [2, 2]
  random_leaves: {count: 20000, shape: disc, size: 0.03, layer: [0.5, 1.5], seed: 1}
  ground: {facet: 0.5}
radiosity: {rays_per_side: 4, sun_samples: 16384}
sensor: {zenith: {from: -60, to: 60, step: 30}, rays: 1024}
