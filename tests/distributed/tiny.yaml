# More ranks than work (mpi_test.py same, on 3 ranks): one soil facet and two leaves, one view; most
# blocks of most splits are empty.
seed: 1
bands:
  - {name: nir, nm: 867}
materials:
  leaf: {reflectance: [0.51], transmittance: [0.43]}
  soil: {reflectance: [0.56]}
scene:
  tile: [1.0, 1.0]
  random_leaves: {count: 2, shape: disc, size: 0.1, layer: [0.3, 0.6], seed: 1}
  ground: {facet: 1.0}
sun: {zenith: 30, azimuth: 180}
radiosity: {rays_per_side: 16, sun_samples: 1024, element_size: off}
sensor: {views: [{zenith: 0, azimuth: 0}], rays: 64, batches: 2}
