solver: psm
case: five-distributions
set:
  material.poissons_ratio: 0.49
  particles.distribution: grid
status: ok
build: commit bd2b67bde9cf+dirty, g++ 12.2.0, flags ' -O3 -DNDEBUG'
quantities:
  E2: 50006579813.16848
  E2_error: 7.033376191791735e-13
  E2_exact: 50006579813.133308
  E2_reuss: 50006579813.134445
  max_angle_deg: 90
  min_angle_deg: 44.999999999999844
  n_indefinite_triangles: 0
  n_particles: 861
  n_triangles: 1600
  nu2: 0.96078431372546957
  nu2_error: 2.1377457627221128e-14
  nu2_exact: 0.96078431372549011
  obtuse_fraction: 0
  reaction_bottom-left_x: 2.5613889875342153e-08
  reaction_bottom_y: 99999.999999919397
  spacing: 0.0050000000000000001
