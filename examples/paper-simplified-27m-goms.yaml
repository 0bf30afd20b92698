# GOMS (Li & Strahler 1992) with the structure of examples/paper-simplified-27m.yaml rather than the
# paper's Table 3: 30 crowns of R = 1.4 m on 27 m x 27 m (lambda R^2 = 30 x 1.96 / 729 = 0.0807),
# b/R = 2.25 / 1.4 = 1.607, crown centres at 9.2 - 2.25 = 6.95 m (h/b = 3.089), all at one height; the
# signatures of Table 3. examples/goms_paper.yaml is Table 3 as printed. docs/paper-simplified.md compares.
#   sylva goms examples/paper-simplified-27m-goms.yaml -o out/simplified-27m-goms
sun: {zenith_deg: 45, azimuth_deg: 180}
view:
  plane_azimuth_deg: 180
  zenith_deg: [-65, 65, 5]
goms:
  lambda_r2: 0.0807
  b_over_r: 1.607
  h_over_b: 3.089
  dh_over_b: 0
  bands:
    - {name: visible, rc: 0.09, rg: 0.10, rz: 0.015}
    - {name: nir, rc: 0.46, rg: 0.15, rz: 0.05}
