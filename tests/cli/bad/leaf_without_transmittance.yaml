# A bad input for the command-line tests (tests/cli/CMakeLists.txt, docs/reliability.md).
bands: {set: sentinel2a-msi, select: [B4, B8]}
materials:
  soil: {reflectance: 0.2}
  leaf: {spectrum: leaf_without_transmittance.csv}
scene:
  tile: [1, 1]
  random_leaves: {count: 10, size: 0.05, layer: [0.3, 1.0]}
  ground: {facet: 0.5}
sun: {zenith: 30, azimuth: 180}
sensor: {zenith: {from: -60, to: 60, step: 30}, rays: 64}
