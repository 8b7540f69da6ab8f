solver: psm
case: hard-stiffness-contrast
set:
  {}
status: ok
build: commit bd2b67bde9cf+dirty, g++ 12.2.0, flags ' -O3 -DNDEBUG'
quantities:
  E2: 46663632686.71225
  E2_over_reuss: 1.0484557177362697
  E2_reuss: 44507013407.742317
  inclusion_area_fraction: 0.09861194557919882
  max_angle_deg: 118.6461428788722
  min_angle_deg: 30.676928560563887
  n_indefinite_triangles: 0
  n_particles: 1090
  n_triangles: 2058
  nu2: 0.30689684299471148
  obtuse_fraction: 0.14917395529640429
  reaction_bottom-left_x: 1.6286383430763607e-07
  reaction_bottom_y: 99999.999999341147
  spacing: 0.0050000000000000001
