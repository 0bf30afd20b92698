# The aspen study's large simplified scene (its section 4, Fig. 8): 27 m x 27 m, trees placed at random,
# LAI 3.1, tree height 9.2 m, ellipsoidal crowns of semi-axes 2.25 m (vertical) and 1.4 m (horizontal)
# (the paper's "diameters", read as semi-axes: they are half the realistic aspen's crown depth 4.5 m and
# width 2.8 m), sun at zenith 45 in the south, views -65..65 in the principal plane, the optics of its
# Table 2 (visible = the green band of Table 1). 30 trees: lambda R^2 = 0.08 of Table 3 with R = 1.4 m.
# Porous crowns (the default scheme); paper-simplified-27m-table2.yaml is the paper's own scheme.
# docs/paper-simplified.md compares both with GOMS.
#   sylva run examples/paper-simplified-27m.yaml -o out/simplified-27m
seed: 1
bands:
  - {name: visible, nm: 557}
  - {name: nir, nm: 867}
materials:   # Table 2
  leaf: {reflectance: [0.122, 0.5143], transmittance: [0.081, 0.4324]}
  bark: {reflectance: [0.200, 0.5434]}
  soil: {reflectance: [0.10775, 0.22015]}
scene:
  tile: [27, 27]
  crowns:
    - count: 30
      placement: random
      seed: 7
      height: 9.2
      crown_base: 4.7          # vertical semi-axis (9.2 - 4.7) / 2 = 2.25 m
      horizontal_radius: 1.4
      lai: 3.1                 # 75.3 m^2 of leaves per tree
      lad: spherical
      facets: [8, 16]          # rings x segments: 128 facets per shell
      shells: 2                # nested porous envelopes (the default)
      trunk_radius: 0.05
  ground: {facet: 0.5}
sun: {zenith: 45, azimuth: 180}
radiosity: {rays_per_side: 64, sun_samples: 16}
sensor:
  type: orthographic
  plane: principal
  zenith: {from: -65, to: 65, step: 5}
  rays: 32768
images:
  - {zenith: 0, azimuth: 0, width: 400, band: nir}
