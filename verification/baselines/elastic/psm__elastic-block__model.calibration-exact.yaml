solver: psm
case: elastic-block
set:
  model.calibration: exact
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
  reaction_bottom_x: 1.4006218407303095e-10
  reaction_bottom_y: 179999.99999999959
  spacing: 0.02
  ux_max_diff_rel: 1.0506857184844482e-13
  ux_rms_diff_rel: 5.6290311363314579e-14
