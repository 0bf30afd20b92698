# The study's first scene with its trees simplified (its section 4, Fig. 7): the three aspens of
# paper-aspen-soil.yaml grown as there, then each replaced by an ellipsoidal porous crown with the same
# envelope (height, crown base, crown diameter, centred on its leaves), the same leaf area, the bark of its
# branches and its measured clumping, over a trunk.
# docs/paper-simplified.md compares the two runs.
#   sylva run examples/paper-simplified-aspen.yaml -o out/simplified-aspen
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
  tile: [4.0, 4.0]
  plants:
    - model: aspen
      count: 3
      placement: random
      min_spacing: 1.8
      seed: 4
      lai: 1.26
      parameters: {height: 9.2, dbh: 0.10, crown_base: 4.7, crown_diameter: 2.8}
  crowns:
    - from: plants         # the trees above, simplified
      facets: [8, 16]
      shells: 2            # nested porous envelopes (the default); 1 is the envelope alone
      trunk_radius: 0.05
      lad: spherical
  ground: {facet: 0.1}
sun: {zenith: 45, azimuth: 180}
radiosity: {sun_samples: 256}   # porous facets: the gap field makes nearby samples agree, so more are needed
sensor:
  type: orthographic
  plane: principal
  zenith: {from: -65, to: 65, step: 5}
  rays: 32768
images:
  - {zenith: 0, azimuth: 0, width: 400}
