solver: psm
case: five-distributions
set:
  material.poissons_ratio: 0.49
  solver.method: explicit
status: ok
build: commit bd2b67bde9cf+dirty, g++ 12.2.0, flags ' -O3 -DNDEBUG'
quantities:
  E2: 50006579872.626266
  E2_error: 1.1897026009609824e-09
  E2_exact: 50006579813.133308
  E2_reuss: 50006579813.134613
  explicit_critical_time_step: 1.5508963372170062e-07
  explicit_steps: 426400
  explicit_time_step: 1.0705348727793619e-07
  explicit_vs_static: 4.8592561489109838e-08
  max_angle_deg: 90
  min_angle_deg: 29.898901838614552
  n_indefinite_triangles: 0
  n_particles: 1010
  n_triangles: 1886
  nu2: 0.96078431351634641
  nu2_error: 2.1768018000379207e-10
  nu2_exact: 0.96078431372549011
  obtuse_fraction: 0
  reaction_bottom-left_x: 0.00038810684966705079
  reaction_bottom_y: 99999.999949835168
  spacing: 0.0050000000000000001
