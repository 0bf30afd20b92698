# Run B of the report's comparison test: tests/cli/small_run.yaml's views and bands over a sparser canopy.
seed: 7
bands:
  - {name: red, nm: 671}
  - {name: nir, nm: 867}
materials:
  leaf: {reflectance: [0.07, 0.51], transmittance: [0.03, 0.43]}
  soil: {reflectance: [0.19, 0.56]}
scene:
  tile: [1, 1]
  random_leaves: {count: 60, shape: disc, size: 0.04, layer: [0.3, 1.0], seed: 2}
  ground: {facet: 0.25}
sun: {zenith: 30, azimuth: 180}
sky: {diffuse_fraction: 0.2}
radiosity: {rays_per_side: 64}
sensor: {zenith: {from: -60, to: 60, step: 15}, rays: 4096}
