solver: psm
case: elastic-block
set:
  model.calibration: paper
status: ok
build: commit bd2b67bde9cf+dirty, g++ 12.2.0, flags ' -O3 -DNDEBUG'
quantities:
  cst_max_abs_ux: 6.9935383037566414e-07
  max_angle_deg: 90
  min_angle_deg: 29.999999999999954
  n_indefinite_triangles: 0
  n_particles: 115
  n_triangles: 190
  obtuse_fraction: 0
  reaction_bottom_x: -1.0913936421275139e-10
  reaction_bottom_y: 179999.99999999994
  spacing: 0.02
  ux_max_diff_rel: 0.031785918470119558
  ux_rms_diff_rel: 0.0083404048789759155
