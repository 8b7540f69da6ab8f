# The report's studies: the runs each section needs and the quantities it collects, one tidy CSV
# per study (psm_verify study reports/studies.yaml --out DIR; docs/harness.md, "Studies"). The
# runs go through the harness's run store, shared with the checks.
studies:
  - id: dogbone-chain
    title: >-
      dogbone-tension (paper 3.3) in the quasi-static limit: the FEM's Rankine peak, the
      particle-spring first break and rate-free peaks (event-driven, three stress measures), and
      the explicit peak at the case's rate (2.5 mm/s), against the spacing h
    runs:
      - case: dogbone-tension
        solver: psm_fem
        set: {sweeps: "[]", fem.failure_model: rankine}
        for_each: {particles.spacing: ["0.004", "0.002", "0.001", "0.0009", "0.0005"]}
      - case: dogbone-tension
        set: {sweeps: "[]", solver.method: event-driven}
        for_each:
          particles.spacing: ["0.004", "0.002", "0.001", "0.0009", "0.0005"]
          model.particle_stress: [cst-average, intact-average, element]
      - case: dogbone-tension
        set: {sweeps: "[]"}
        for_each: {particles.spacing: ["0.004", "0.002", "0.001", "0.0009", "0.0005"]}
    columns: [peak_force, first_break_force, displacement_at_peak, elastic_stiffness, n_particles,
              n_events, peak_event, broken_springs, time_to_peak_seconds, events_per_second,
              explicit_steps, solve_seconds, wall_seconds]
    timeout: 3600

  - id: ucs-psi
    title: >-
      ucs-compression (paper 3.4) in the quasi-static limit: the event-driven peak, and what
      follows it (the force left at the end, how far past the peak the specimen carries load),
      against the sliding friction angle psi, at two spacings
    runs:
      - case: ucs-compression
        set: {sweeps: "[]", solver.method: event-driven}
        for_each:
          particles.spacing: ["0.005", "0.0028"]
          material.sliding_friction_angle: ["10", "20", "30"]
    columns: [peak_stress, peak_force, displacement_at_peak, final_force_ratio,
              final_displacement_ratio, n_particles, n_events, broken_tension, broken_shear,
              stop_reason, solve_seconds]
    timeout: 3600

  - id: dogbone-variants
    title: >-
      dogbone-tension (paper 3.3) variants 1, 2, 3 and 5 in the quasi-static limit (event-driven,
      the paper's size), beside the FEM's Rankine peak on the same particles: 1 particle-stress
      criterion on D4 packed h = 0.9 mm; 2 conventional criterion on the same particles; 3 the
      conventional DEM (calibration dem, conventional criterion); 5 particle-stress criterion on
      the FEM mesh nodes (D3 mesh, h = 1.15 mm)
    runs:
      - case: dogbone-tension
        set: {sweeps: "[]", solver.method: event-driven}
        for_each: {model.criterion: [particle-stress, conventional]}
      - case: dogbone-tension
        set: {sweeps: "[]", solver.method: event-driven, model.calibration: dem,
              model.criterion: conventional}
      - case: dogbone-tension
        set: {sweeps: "[]", solver.method: event-driven, particles.distribution: mesh,
              particles.spacing: "0.00115"}
      - case: dogbone-tension
        solver: psm_fem
        set: {sweeps: "[]", fem.failure_model: rankine}
      - case: dogbone-tension
        solver: psm_fem
        set: {sweeps: "[]", fem.failure_model: rankine, particles.distribution: mesh,
              particles.spacing: "0.00115"}
    columns: [peak_force, first_break_force, displacement_at_peak, elastic_stiffness, n_particles,
              n_events, broken_springs, solve_seconds, wall_seconds]
    timeout: 3600
