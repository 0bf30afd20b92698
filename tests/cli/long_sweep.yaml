# A sweep long enough to be interrupted (tests/cli/interrupt.sh).
bands:
  - {name: red, nm: 671}
materials:
  leaf: {reflectance: [0.07], transmittance: [0.03]}
  soil: {reflectance: [0.19]}
scene:
  tile: [2, 2]
  random_leaves: {count: 20000, shape: disc, size: 0.03, layer: [0.5, 1.5], seed: 1}
  ground: {facet: 0.5}
radiosity: {rays_per_side: 4, sun_samples: 4096}
sensor: {zenith: {from: -60, to: 60, step: 30}, rays: 1024}
sweep:
  sun.zenith: [20, 40, 60]
