solver: psm
case: five-distributions
set:
  solver.method: explicit
  particles.distribution: mesh
status: ok
build: commit bd2b67bde9cf+dirty, g++ 12.2.0, flags ' -O3 -DNDEBUG'
quantities:
  E2: 40122479150.90313
  E2_error: 1.0053578188042893e-10
  E2_exact: 40122479146.869385
  E2_reuss: 40122479146.869446
  explicit_critical_time_step: 7.1694197441180579e-07
  explicit_steps: 12700
  explicit_time_step: 4.9488245406806609e-07
  explicit_vs_static: 3.209944819009241e-08
  max_angle_deg: 118.6461428788722
  min_angle_deg: 30.676928560563887
  n_indefinite_triangles: 0
  n_particles: 1090
  n_triangles: 2058
  nu2: 0.29870129807195833
  nu2_error: 2.1069220667652398e-09
  nu2_exact: 0.29870129870129869
  obtuse_fraction: 0.14917395529640429
  reaction_bottom-left_x: 0.00021910543407164534
  reaction_bottom_y: 100000.00000270994
  spacing: 0.0050000000000000001
