solver: psm_fem
case: five-distributions
set:
  particles.distribution: jitter
status: ok
build: "?"
quantities:
  E2: 40122479146.86982
  E2_error: 1.0838699340820314e-14
  E2_exact: 40122479146.869385
  E2_reuss: 40122479146.869461
  linear_solves: 1
  max_angle_deg: 120.01200334115416
  min_angle_deg: 13.463245423001565
  n_dofs: 2020
  n_particles: 1010
  n_triangles: 1886
  nu2: 0.29870129870129969
  nu2_error: 3.3451502437618847e-15
  nu2_exact: 0.29870129870129869
  obtuse_fraction: 0.062036055143160129
  reaction_bottom-left_x: -5.0404562546297669e-11
  reaction_bottom_y: 99999.999999998734
  spacing: 0.0050000000000000001
