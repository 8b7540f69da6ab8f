solver: psm
case: five-distributions
set:
  material.poissons_ratio: 0.49
  particles.distribution: mesh
status: ok
build: commit bd2b67bde9cf+dirty, g++ 12.2.0, flags ' -O3 -DNDEBUG'
quantities:
  E2: 50006579813.124908
  E2_error: 1.6797716241133841e-13
  E2_exact: 50006579813.133308
  E2_reuss: 50006579813.133415
  max_angle_deg: 118.6461428788722
  min_angle_deg: 30.676928560563887
  n_indefinite_triangles: 0
  n_particles: 1090
  n_triangles: 2058
  nu2: 0.96078431372548867
  nu2_error: 1.5021997251560794e-15
  nu2_exact: 0.96078431372549011
  obtuse_fraction: 0.14917395529640429
  reaction_bottom-left_x: 3.8425749385634689e-09
  reaction_bottom_y: 100000.00000002419
  spacing: 0.0050000000000000001
