solver: psm
case: five-distributions
set:
  material.poissons_ratio: 0.49
  particles.distribution: hex
status: ok
build: commit bd2b67bde9cf+dirty, g++ 12.2.0, flags ' -O3 -DNDEBUG'
quantities:
  E2: 50006579813.12188
  E2_error: 2.2854658427991363e-13
  E2_exact: 50006579813.133308
  E2_reuss: 50006579813.134613
  max_angle_deg: 90
  min_angle_deg: 29.898901838614552
  n_indefinite_triangles: 0
  n_particles: 1010
  n_triangles: 1886
  nu2: 0.960784313725488
  nu2_error: 2.1955226752281158e-15
  nu2_exact: 0.96078431372549011
  obtuse_fraction: 0
  reaction_bottom-left_x: -1.969047704700601e-10
  reaction_bottom_y: 100000.00000002305
  spacing: 0.0050000000000000001
