solver: psm_fem
case: five-distributions
set:
  particles.distribution: packed
status: ok
build: "?"
quantities:
  E2: 40122479146.869293
  E2_error: 2.2818314401726978e-15
  E2_exact: 40122479146.869385
  E2_reuss: 40122479146.869377
  linear_solves: 1
  max_angle_deg: 111.80285334750089
  min_angle_deg: 30.304430058650468
  n_dofs: 1526
  n_particles: 763
  n_triangles: 1404
  nu2: 0.29870129870129941
  nu2_error: 2.4159418427169167e-15
  nu2_exact: 0.29870129870129869
  obtuse_fraction: 0.1631054131054131
  reaction_bottom-left_x: -5.6488080500061965e-10
  reaction_bottom_y: 99999.999999999243
  spacing: 0.0050000000000000001
