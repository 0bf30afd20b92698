# A look-up table (LUT) for retrieving LAI from Sentinel-2 reflectance (docs/lut.md works it through): the
# study's aspen-over-soil plot (examples/paper-aspen-soil.yaml: 3 aspens on 4 m x 4 m of bare soil) in five
# Sentinel-2A MSI bands that carry the LAI signal (B3 green, B4 red, B5 red edge, B8A narrow NIR, B11 SWIR),
# swept over the aspens' LAI (8 values) and the sun's zenith (3 values): 24 combinations, 5 views each.
# The optics are the synthetic spectra of data/spectra/ (not measured: data/spectra/README.md); bark is a
# constant 0.25. `sylva run examples/lut-sentinel2-lai.yaml -o OUT` writes OUT/lut.nc (docs/lut.md) besides
# the sweep's brf.csv and energy.csv; python/sylva/lut.py inverts it.
# Measured: `sylva run examples/lut-sentinel2-lai.yaml -o /tmp/lut` takes 36 s on 2 cores (69 s of CPU, 1.5 s a
# combination; 234 MB peak).
seed: 1
bands: {set: sentinel2a-msi, select: [B3, B4, B5, B8A, B11]}
materials:
  soil: {spectrum: ../data/spectra/soil.csv}
  leaf: {spectrum: ../data/spectra/leaf.csv}   # has a transmittance column: a leaf
  bark: {reflectance: 0.25}                     # one number for every band
scene:
  tile: [4.0, 4.0]
  plants:
    - model: aspen
      count: 3
      placement: random
      min_spacing: 1.8
      seed: 4
      lai: 1.26   # swept below
      parameters: {height: 9.2, dbh: 0.10, crown_base: 4.7, crown_diameter: 2.8}
  ground: {facet: 0.1}
sun: {zenith: 45, azimuth: 180}   # zenith swept below
sensor:
  type: orthographic
  plane: principal
  zenith: [-30, -15, 0, 15, 30]   # nadir and Sentinel-2-like off-nadir views (> 0 on the sun's side)
  rays: 65536
  batches: 32   # as the paper's plot: the standard error's own noise +-13%
sweep:
  scene.plants[0].lai: {from: 0.5, to: 4.0, step: 0.5}   # dimension scene_plants_0_lai in lut.nc
  sun.zenith: [30, 45, 60]                                 # dimension sun_zenith
