solver: psm_fem
case: five-distributions
set:
  particles.distribution: grid
status: ok
build: "?"
quantities:
  E2: 40122479146.871048
  E2_error: 4.1453271163137345e-14
  E2_exact: 40122479146.869385
  E2_reuss: 40122479146.868889
  linear_solves: 1
  max_angle_deg: 90
  min_angle_deg: 44.999999999999844
  n_dofs: 1722
  n_particles: 861
  n_triangles: 1600
  nu2: 0.29870129870129514
  nu2_error: 1.1893867533375591e-14
  nu2_exact: 0.29870129870129869
  obtuse_fraction: 0
  reaction_bottom-left_x: 1.1720715791533387e-09
  reaction_bottom_y: 99999.999999993393
  spacing: 0.0050000000000000001
