# The resume test of a sweep (mpi_test.py resume): radiosity.yaml over six sun zeniths, each combination a
# second or two, so that a SIGKILL finds some of them recorded and some not.
seed: 3
bands:
  - {name: red, nm: 671}
  - {name: nir, nm: 867}
materials:
  leaf: {reflectance: [0.0702, 0.5143], transmittance: [0.033, 0.4324]}
  soil: {reflectance: [0.1880, 0.5624]}
scene:
  tile: [2.0, 2.0]
  random_leaves: {count: 3000, shape: disc, size: 0.03, layer: [0.5, 1.5], seed: 2}
  ground: {facet: 0.1}
sun: {zenith: 40, azimuth: 180}
sky: {diffuse_fraction: 0.2}
radiosity: {rays_per_side: 256, sun_samples: 256}
sensor: {zenith: {from: -60, to: 60, step: 20}, rays: 32768}
sweep:
  sun.zenith: [10, 20, 30, 40, 50, 60]
