solver: psm_fem
case: hard-stiffness-contrast
set:
  fem.linear_solver: cg-amg
status: ok
build: "?"
quantities:
  E2: 46663632686.453506
  E2_over_reuss: 1.0484557177304561
  E2_reuss: 44507013407.742317
  cg_iterations: 41
  inclusion_area_fraction: 0.09861194557919882
  linear_solves: 1
  max_angle_deg: 118.6461428788722
  min_angle_deg: 30.676928560563887
  n_dofs: 2180
  n_particles: 1090
  n_triangles: 2058
  nu2: 0.30689684299598746
  obtuse_fraction: 0.14917395529640429
  reaction_bottom-left_x: 1.994923606307708e-07
  reaction_bottom_y: 99999.999999905966
  spacing: 0.0050000000000000001
