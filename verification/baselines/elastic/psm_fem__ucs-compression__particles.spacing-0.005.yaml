solver: psm_fem
case: ucs-compression
set:
  particles.spacing: 0.005
status: ok
build: "?"
quantities:
  curve_points: 101
  cutbacks: 0
  end_time: 0.0024999999999999988
  increments: 100
  linear_solves: 198
  max_angle_deg: 116.1372383000131
  max_newton_iterations_per_increment: 3
  min_angle_deg: 31.931380849993445
  n_dofs: 578
  n_particles: 289
  n_plastic_triangles: 516
  n_triangles: 516
  newton_iterations: 198
  obtuse_fraction: 0.13372093023255813
  peak_displacement: -2.6000000000000005e-05
  peak_force: -519615.24227066309
  peak_step: 52
  peak_stress: 10392304.845413262
  spacing: 0.0050000000000000001
