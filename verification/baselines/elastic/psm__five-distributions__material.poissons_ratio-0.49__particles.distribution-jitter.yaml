solver: psm
case: five-distributions
set:
  material.poissons_ratio: 0.49
  particles.distribution: jitter
status: ok
build: commit bd2b67bde9cf+dirty, g++ 12.2.0, flags ' -O3 -DNDEBUG'
quantities:
  E2: 50006579813.144333
  E2_error: 2.2046049017655222e-13
  E2_exact: 50006579813.133308
  E2_reuss: 50006579813.133392
  max_angle_deg: 120.01200334115416
  min_angle_deg: 13.463245423001565
  n_indefinite_triangles: 0
  n_particles: 1010
  n_triangles: 1886
  nu2: 0.96078431372547557
  nu2_error: 1.5137551076572798e-14
  nu2_exact: 0.96078431372549011
  obtuse_fraction: 0.062036055143160129
  reaction_bottom-left_x: 2.2583400075119507e-08
  reaction_bottom_y: 99999.99999997759
  spacing: 0.0050000000000000001
