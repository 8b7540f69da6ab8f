solver: psm
case: five-distributions
set:
  model.calibration: paper
  particles.distribution: packed
status: ok
build: commit bd2b67bde9cf+dirty, g++ 12.2.0, flags ' -O3 -DNDEBUG'
quantities:
  E2: 40508714882.950554
  E2_error: 0.0096264175169072461
  E2_exact: 40122479146.869385
  E2_reuss: 40122479146.869377
  max_angle_deg: 111.80285334750089
  min_angle_deg: 30.304430058650468
  n_indefinite_triangles: 429
  n_particles: 763
  n_triangles: 1404
  nu2: 0.29462999426850733
  nu2_error: 0.013630019188040628
  nu2_exact: 0.29870129870129869
  obtuse_fraction: 0.1631054131054131
  reaction_bottom-left_x: -6.7467453845893033e-10
  reaction_bottom_y: 100000.00000000128
  spacing: 0.0050000000000000001
