solver: psm_fem
case: hard-stiffness-contrast
set:
  {}
status: ok
build: "?"
quantities:
  E2: 46663632686.539429
  E2_over_reuss: 1.0484557177323868
  E2_reuss: 44507013407.742317
  inclusion_area_fraction: 0.09861194557919882
  linear_solves: 1
  max_angle_deg: 118.6461428788722
  min_angle_deg: 30.676928560563887
  n_dofs: 2180
  n_particles: 1090
  n_triangles: 2058
  nu2: 0.30689684299568054
  obtuse_fraction: 0.14917395529640429
  reaction_bottom-left_x: 2.9096949738516287e-08
  reaction_bottom_y: 100000.00000013194
  spacing: 0.0050000000000000001
