# A realistic 27 m x 27 m aspen stand, the size of the study's large simplified scene but with real leaves:
# 60 trees of 9.2 m, LAI 3.1 (about 10^6 leaves of 20-25 cm^2), soil of 0.5 m facets; sun at zenith 45, azimuth
# 180; views in the principal plane from -65 to +65 degrees; optics of the study's Table 1.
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
  tile: [27.0, 27.0]
  plants:
    - model: aspen
      count: 60
      placement: random
      min_spacing: 1.8
      seed: 4
      lai: 3.1
      parameters: {height: 9.2, dbh: 0.10, crown_base: 4.7, crown_diameter: 2.8, shoots_per_branch: 18, leaves_per_shoot: 24}
  ground: {facet: 0.5}
sun: {zenith: 45, azimuth: 180}
sensor:
  type: orthographic
  plane: principal
  zenith: {from: -65, to: 65, step: 5}
  rays: 40000
