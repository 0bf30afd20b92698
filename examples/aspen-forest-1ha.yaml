# A hectare of realistic aspen forest: the 27 m stand's trees (9.2 m, LAI 3.1) at its density, 823 of them on a
# 100 m x 100 m tile, 20 grown and the others planted as copies of them turned about the vertical (every leaf of
# every copy is still its own patch: 13.5 M leaves, 20.3 M patches, 21.6 M elements); soil of 0.5 m facets; sun at
# zenith 45, azimuth 180; views in the principal plane from -65 to +65 degrees; optics of the study's Table 1.
# About 52 minutes and 19 GB on a 2-core machine with 24 GB (docs/performance.md, "A hectare of forest");
# bench/forest/hectare.sh runs it with the memory of every stage.
seed: 1
bands:
  - {name: blue, nm: 446}
  - {name: green, nm: 557}
  - {name: red, nm: 671}
  - {name: nir, nm: 867}
materials:   # Table 1
  soil: {reflectance: [0.0506, 0.1455, 0.1880, 0.5624]}
  leaf: {reflectance: [0.0537, 0.1220, 0.0702, 0.5143], transmittance: [0.095, 0.081, 0.033, 0.4324]}
  bark: {reflectance: [0.1368, 0.20, 0.2215, 0.5434]}
scene:
  tile: [100.0, 100.0]
  plants:
    - model: aspen
      count: 823
      placement: random
      min_spacing: 1.8
      seed: 4
      lai: 3.1
      distinct: 20
      parameters: {height: 9.2, dbh: 0.10, crown_base: 4.7, crown_diameter: 2.8, shoots_per_branch: 18, leaves_per_shoot: 24}
  ground: {facet: 0.5}
sun: {zenith: 45, azimuth: 180}
sensor:
  type: orthographic
  plane: principal
  zenith: {from: -65, to: 65, step: 5}
  rays: 40000
