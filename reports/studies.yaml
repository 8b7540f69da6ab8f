# The report's studies: the runs each section needs and the quantities it collects, one tidy CSV
# per study (psm_verify study reports/studies.yaml --out DIR; docs/harness.md, "Studies"). The
# runs go through the harness's run store, shared with the checks.
studies:
  # ---- the failure section at the cases' loading rates (paper 3.3, 3.4; issue 13 part 7) ------
  # The runs the cases' own sweeps made (one run block per variant, so that each is a line: its
  # curve, broken springs and particle fields are exported under its name).

  - id: dogbone-failure
    title: >-
      dogbone-tension (paper 3.3, Fig. 14-16) at the case's loading rate (top pulled at 2.5 mm/s,
      explicit, local damping 0.7, exact calibration, 1 thread): the paper's variants 1, 2, 3 and 5
      and variant 4, the FEM with a Rankine criterion (sequentially linear analysis) on the packed
      particles
    runs:
      - {case: dogbone-tension, line: "1 particle-stress", set: {sweeps: "[]", model.criterion: particle-stress}}
      - {case: dogbone-tension, line: "2 conventional criterion", set: {sweeps: "[]", model.criterion: conventional}}
      - {case: dogbone-tension, line: "3 DEM, conventional", set: {sweeps: "[]", model.calibration: dem, model.criterion: conventional}}
      - {case: dogbone-tension, line: "5 particle-stress, FEM-mesh nodes",
         set: {sweeps: "[]", particles.distribution: mesh, particles.spacing: "0.00115"}}
      - {case: dogbone-tension, solver: psm_fem, line: "4 FEM Rankine (SLA)", set: {sweeps: "[]", fem.failure_model: rankine}}
    columns: [peak_force, elastic_stiffness, broken_springs, n_particles, solve_seconds, wall_seconds]
    derived:
      - {name: peak_vs_fem, of: peak_force, relative_to: "4 FEM Rankine (SLA)"}
      - {name: stiffness_vs_fem, of: elastic_stiffness, relative_to: "4 FEM Rankine (SLA)"}
    table:
      rows: [line]
      row_quantities: [n_particles]
      cells:
        - {quantity: peak_force, title: "peak [kN/m]", scale: 1.0e-3, format: "%.1f"}
        - {quantity: peak_vs_fem, title: "vs FEM [%]", scale: 100, format: "%+.1f"}
        - {quantity: elastic_stiffness, title: "elastic stiffness [GN/m²]", scale: 1.0e-9, format: "%.2f"}
        - {quantity: stiffness_vs_fem, title: "vs FEM [%]", scale: 100, format: "%+.1f"}
        - {quantity: broken_springs, title: broken springs, format: "%.0f"}
    export: [broken_springs.csv, particles.csv]
    curves: {file: curve.csv, x: displacement, y: force}
    timeout: 3600

  - id: ucs-failure
    title: >-
      ucs-compression (paper 3.4, Fig. 18-20) at the case's loading rate (platen 20 mm/s,
      explicit, D3 mesh h = 1.4 mm, frictionless platens, particle-stress criterion): the peak
      stress against the sliding friction angle psi = 10 ... 30 deg, and the FEM with
      Mohr-Coulomb (associated, perfect plasticity)
    runs:
      - {case: ucs-compression, line: "psm psi = 10", set: {sweeps: "[]", material.sliding_friction_angle: "10"}}
      - {case: ucs-compression, line: "psm psi = 15", set: {sweeps: "[]", material.sliding_friction_angle: "15"}}
      - {case: ucs-compression, line: "psm psi = 20", set: {sweeps: "[]", material.sliding_friction_angle: "20"}}
      - {case: ucs-compression, line: "psm psi = 25", set: {sweeps: "[]", material.sliding_friction_angle: "25"}}
      - {case: ucs-compression, line: "psm psi = 30", set: {sweeps: "[]", material.sliding_friction_angle: "30"}}
      - {case: ucs-compression, solver: psm_fem, line: "FEM Mohr-Coulomb", set: {sweeps: "[]"}}
    columns: [peak_stress, n_particles, solve_seconds, wall_seconds]
    table:
      - name: peaks
        rows: [line]
        cells: [{quantity: peak_stress, title: "peak stress [MPa]", scale: 1.0e-6, format: "%.3f"}]
      - name: psi
        rows: [material.sliding_friction_angle]
        cells: [{quantity: peak_stress, title: "peak stress [MPa]", scale: 1.0e-6, format: "%.4f"}]
    facts:
      - {name: fem_peak, text: "the FEM's peak stress [MPa]", quantity: peak_stress, reduce: max,
         line: FEM Mohr-Coulomb, scale: 1.0e-6, format: "%.3f"}
      - {text: "psi at which the particle-spring peak equals 2c tan(45 + phi/2) = 10.392 MPa (linear interpolation) [deg]",
         quantity: peak_stress, reduce: crossing, value: 10.392304845e6, along: material.sliding_friction_angle,
         format: "%.1f"}
      - {text: "the particle-spring peak from psi = 10 to 30 deg [MPa]", quantity: peak_stress, reduce: change,
         along: material.sliding_friction_angle, scale: 1.0e-6, format: "%.2f"}
    export: [broken_springs.csv, particles.csv]
    curves: {file: curve.csv, x: displacement, y: force}
    timeout: 3600

  # ---- the failure studies in the quasi-static limit ------------------------------------------
  - id: dogbone-chain
    title: >-
      dogbone-tension (paper 3.3) in the quasi-static limit: the FEM's Rankine peak, the
      particle-spring first break and rate-free peaks (event-driven, three stress measures), and
      the explicit peak at the case's rate (2.5 mm/s), against the spacing h
    runs:
      - case: dogbone-tension
        solver: psm_fem
        line: FEM Rankine (SLA)
        set: {sweeps: "[]", fem.failure_model: rankine}
        for_each: {particles.spacing: &chain_h ["0.004", "0.002", "0.001", "0.0009", "0.0005"]}
      - case: dogbone-tension
        line: rate-free cst-average
        set: {sweeps: "[]", solver.method: event-driven}
        for_each: {particles.spacing: *chain_h, model.particle_stress: [cst-average]}
      - case: dogbone-tension
        line: rate-free intact-average
        set: {sweeps: "[]", solver.method: event-driven}
        for_each: {particles.spacing: *chain_h, model.particle_stress: [intact-average]}
      - case: dogbone-tension
        line: rate-free element
        set: {sweeps: "[]", solver.method: event-driven}
        for_each: {particles.spacing: *chain_h, model.particle_stress: [element]}
      - case: dogbone-tension
        line: explicit 2.5 mm/s
        set: {sweeps: "[]"}
        for_each: {particles.spacing: *chain_h}
    columns: [peak_force, first_break_force, displacement_at_peak, elastic_stiffness, n_particles,
              n_events, peak_event, broken_springs, time_to_peak_seconds, events_per_second,
              explicit_steps, solve_seconds, wall_seconds]
    derived:
      - {name: vs_fem, of: peak_force, relative_to: FEM Rankine (SLA), match: [particles.spacing]}
      - {name: vs_rate_free, of: peak_force, relative_to: rate-free cst-average, match: [particles.spacing]}
    table:
      - name: chain
        rows: [particles.spacing]
        columns: line
        format: "%.2f"
        scale: 1.0e-3
        cells:
          - {quantity: peak_force, title: "[kN/m]"}
          - {quantity: first_break_force, title: "first break [kN/m]", line: rate-free cst-average}
          - {quantity: vs_fem, title: "vs FEM [%]", scale: 100, format: "%+.2f", line: rate-free cst-average}
          - {quantity: vs_rate_free, title: "vs rate-free [%]", scale: 100, format: "%+.2f", line: explicit 2.5 mm/s}
      - name: figure
        rows: [particles.spacing]
        columns: line
        format: "%.3f"
        scale: 1.0e-3
        cells:
          - {quantity: peak_force, title: "peak"}
          - {quantity: first_break_force, title: "first break", line: rate-free cst-average}
    facts:
      - {text: "observed order of the cst-average gap to the FEM between the coarsest and the finest h",
         quantity: vs_fem, reduce: order, along: particles.spacing, line: rate-free cst-average, format: "%.2f"}
      - {text: "largest |element peak / FEM peak - 1| over h (the same model where it is below 1e-4)",
         quantity: vs_fem, reduce: max_abs, line: rate-free element, format: "%.1e", expect: {at_most: 1.0e-4}}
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
    derived:
      - {name: end_stress, of: peak_stress, times: final_force_ratio}
      - {name: peak_vs_analytic, of: peak_stress, relative_to_value: 10.392304845e6}
    table:
      - name: psi
        rows: [material.sliding_friction_angle]
        columns: particles.spacing
        format: "%.3f"
        cells:
          - {quantity: peak_stress, title: "peak [MPa]", scale: 1.0e-6}
          - {quantity: end_stress, title: "end stress [MPa]", scale: 1.0e-6}
          - {quantity: final_displacement_ratio, title: "last displacement / peak displacement"}
      - name: ductility
        rows: [material.sliding_friction_angle]
        columns: particles.spacing
        format: "%.4f"
        cells: [final_displacement_ratio]
    facts:
      - {text: "largest |peak / 10.392 MPa - 1|", quantity: peak_vs_analytic, reduce: max_abs, format: "%.1e"}
      - {text: "how the runs ended", quantity: stop_reason, reduce: tally}
      - {text: "last displacement / peak displacement from the smallest to the largest psi that ran", quantity: final_displacement_ratio,
         reduce: change, along: material.sliding_friction_angle, per: particles.spacing, format: "%.2f"}
      - {text: "the rate-free peak's relative change from the smallest to the largest psi that ran", quantity: peak_stress,
         reduce: relative_change, along: material.sliding_friction_angle, per: particles.spacing, format: "%+.2e"}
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
        line: 1 particle-stress
        set: {sweeps: "[]", solver.method: event-driven}
        for_each: {model.criterion: [particle-stress]}
      - case: dogbone-tension
        line: 2 conventional criterion
        set: {sweeps: "[]", solver.method: event-driven}
        for_each: {model.criterion: [conventional]}
      - case: dogbone-tension
        line: 3 DEM, conventional
        set: {sweeps: "[]", solver.method: event-driven, model.calibration: dem,
              model.criterion: conventional}
      - case: dogbone-tension
        line: 5 particle-stress, FEM-mesh nodes
        set: {sweeps: "[]", solver.method: event-driven, particles.distribution: mesh,
              particles.spacing: "0.00115"}
      - case: dogbone-tension
        solver: psm_fem
        line: FEM Rankine (SLA)
        set: {sweeps: "[]", fem.failure_model: rankine}
      - case: dogbone-tension
        solver: psm_fem
        line: FEM Rankine (SLA)
        set: {sweeps: "[]", fem.failure_model: rankine, particles.distribution: mesh,
              particles.spacing: "0.00115"}
    columns: [peak_force, first_break_force, displacement_at_peak, elastic_stiffness, distribution,
              n_particles, n_events, broken_springs, solve_seconds, wall_seconds]
    derived:
      - {name: fem_peak, of: peak_force, reference: FEM Rankine (SLA), match: [particles.distribution]}
      - {name: vs_fem, of: peak_force, relative_to: FEM Rankine (SLA), match: [particles.distribution]}
      - {name: stiffness_vs_fem, of: elastic_stiffness, relative_to: FEM Rankine (SLA), match: [particles.distribution]}
      - {name: stiffness_vs_1, of: elastic_stiffness, relative_to: 1 particle-stress}
    table:
      rows: [line]
      row_quantities: [distribution, n_particles]
      format: "%.2f"
      cells:
        - {quantity: first_break_force, title: "first break [kN/m]", scale: 1.0e-3}
        - {quantity: peak_force, title: "rate-free peak [kN/m]", scale: 1.0e-3}
        - {quantity: fem_peak, title: "FEM [kN/m]", scale: 1.0e-3}
        - {quantity: vs_fem, title: "vs FEM [%]", scale: 100, format: "%+.1f"}
        - {quantity: elastic_stiffness, title: "stiffness [GN/m²]", scale: 1.0e-9}
        - {quantity: stiffness_vs_fem, title: "vs FEM [%]", scale: 100, format: "%+.1f"}
    facts:
      - {name: e1, text: "variant 1 about 12 % below the FEM (between -18 and -6 %) [%]", quantity: vs_fem,
         reduce: max, line: 1 particle-stress, scale: 100, format: "%+.1f", expect: {between: [-18, -6]}}
      - {text: "variant 2 (conventional criterion) greatly above the FEM (more than +10 %) [%]", quantity: vs_fem,
         reduce: max, line: 2 conventional criterion, scale: 100, format: "%+.1f", expect: {at_least: 10}}
      - {text: "variant 3 (DEM) too soft: its stiffness against variant 1's (below -1 %) [%]", quantity: stiffness_vs_1,
         reduce: max, line: "3 DEM, conventional", scale: 100, format: "%+.1f", expect: {at_most: -1}}
      - {text: "variant 5 (FEM-mesh nodes) closer to the FEM than variant 1 [%]", quantity: vs_fem,
         reduce: max, line: "5 particle-stress, FEM-mesh nodes", scale: 100, format: "%+.1f", expect: {abs_below: e1}}
    timeout: 3600

  # ---- speed against error on the elastic problems with closed forms (issue 13 part 5) ----
  # A line per method over four spacings, each run three times (the explicit cantilever once:
  # 92 s at h = 2.5 mm); psm_verify writes ID.lines.dat (the figure) and ID.md (the tables).

  - id: speed-error-square
    title: >-
      the manufactured square (1 m, plane strain, body force, tractions on two sides, displacements on two): the relative energy norm of the error against the solve time, a line per method
      over h, hex distribution, material rock-38
    repeat: 3
    runs:
      - {case: manufactured-square, line: "psm static, exact (P1)", set: {sweeps: "[]", solver.method: static, model.calibration: exact},
         for_each: {particles.spacing: ["0.1", "0.05", "0.025", "0.0125"]}}
      - {case: manufactured-square, line: "psm static, paper", set: {sweeps: "[]", solver.method: static, model.calibration: paper},
         for_each: {particles.spacing: ["0.1", "0.05", "0.025", "0.0125"]}}
      - {case: manufactured-square, line: "psm static, paper-fit8", set: {sweeps: "[]", solver.method: static, model.calibration: paper-fit8},
         for_each: {particles.spacing: ["0.1", "0.05", "0.025", "0.0125"]}}
      - {case: manufactured-square, line: "psm static, dem", set: {sweeps: "[]", solver.method: static, model.calibration: dem},
         for_each: {particles.spacing: ["0.1", "0.05", "0.025", "0.0125"]}}
      - {case: manufactured-square, line: "psm explicit, exact", set: {sweeps: "[]", solver.method: explicit, model.calibration: exact},
         for_each: {particles.spacing: ["0.1", "0.05", "0.025", "0.0125"]}}
      - {case: manufactured-square, solver: psm_fem, line: "FEM P1, direct", set: {sweeps: "[]", fem.degree: 1, fem.linear_solver: direct},
         for_each: {particles.spacing: ["0.1", "0.05", "0.025", "0.0125"]}}
      - {case: manufactured-square, solver: psm_fem, line: "FEM P1, CG+AMG", set: {sweeps: "[]", fem.degree: 1, fem.linear_solver: cg-amg},
         for_each: {particles.spacing: ["0.1", "0.05", "0.025", "0.0125"]}}
      - {case: manufactured-square, solver: psm_fem, line: "FEM P2, direct", set: {sweeps: "[]", fem.degree: 2, fem.linear_solver: direct},
         for_each: {particles.spacing: ["0.1", "0.05", "0.025", "0.0125"]}}
      - {case: manufactured-square, solver: psm_fem, line: "FEM P2, CG+AMG", set: {sweeps: "[]", fem.degree: 2, fem.linear_solver: cg-amg},
         for_each: {particles.spacing: ["0.1", "0.05", "0.025", "0.0125"]}}
      - {case: manufactured-square, solver: psm_fem, line: "FEM P3, direct", set: {sweeps: "[]", fem.degree: 3, fem.linear_solver: direct},
         for_each: {particles.spacing: ["0.1", "0.05", "0.025", "0.0125"]}}
      - {case: manufactured-square, solver: psm_fem, line: "FEM P3, CG+AMG", set: {sweeps: "[]", fem.degree: 3, fem.linear_solver: cg-amg},
         for_each: {particles.spacing: ["0.1", "0.05", "0.025", "0.0125"]}}
    columns: [energy_error_relative, l2_error_relative, point_stress_error, solve_seconds, wall_seconds,
              n_particles, n_dofs, explicit_steps, mpi_init_seconds]
    lines:
      x: solve_seconds
      y: energy_error_relative
      along: particles.spacing
      x_label: solve time [s]
      y_label: relative energy error
      along_label: h [mm]
      along_scale: 1000
      targets: [1.0e-2, 1.0e-3, 1.0e-4]
      cost_to_match: [["FEM P1, direct", "FEM P2, direct"], ["FEM P2, direct", "FEM P3, direct"]]

  - id: speed-error-cantilever
    title: >-
      the cantilever with a parabolic end shear (0.5 x 0.1 m, plane stress, Timoshenko and Goodier's exact solution): the relative energy norm of the error against the solve time, a line per method
      over h, hex distribution, material rock-38
    repeat: 3
    runs:
      - {case: cantilever-end-shear, line: "psm static, exact (P1)", set: {sweeps: "[]", solver.method: static, model.calibration: exact},
         for_each: {particles.spacing: ["0.02", "0.01", "0.005", "0.0025"]}}
      - {case: cantilever-end-shear, line: "psm static, paper", set: {sweeps: "[]", solver.method: static, model.calibration: paper},
         for_each: {particles.spacing: ["0.02", "0.01", "0.005", "0.0025"]}}
      - {case: cantilever-end-shear, line: "psm static, paper-fit8", set: {sweeps: "[]", solver.method: static, model.calibration: paper-fit8},
         for_each: {particles.spacing: ["0.02", "0.01", "0.005", "0.0025"]}}
      - {case: cantilever-end-shear, line: "psm static, dem", set: {sweeps: "[]", solver.method: static, model.calibration: dem},
         for_each: {particles.spacing: ["0.02", "0.01", "0.005", "0.0025"]}}
      - {case: cantilever-end-shear, line: "psm explicit, exact", set: {sweeps: "[]", solver.method: explicit, model.calibration: exact}, repeat: 1,
         for_each: {particles.spacing: ["0.02", "0.01", "0.005", "0.0025"]}}
      - {case: cantilever-end-shear, solver: psm_fem, line: "FEM P1, direct", set: {sweeps: "[]", fem.degree: 1, fem.linear_solver: direct},
         for_each: {particles.spacing: ["0.02", "0.01", "0.005", "0.0025"]}}
      - {case: cantilever-end-shear, solver: psm_fem, line: "FEM P1, CG+AMG", set: {sweeps: "[]", fem.degree: 1, fem.linear_solver: cg-amg},
         for_each: {particles.spacing: ["0.02", "0.01", "0.005", "0.0025"]}}
      - {case: cantilever-end-shear, solver: psm_fem, line: "FEM P2, direct", set: {sweeps: "[]", fem.degree: 2, fem.linear_solver: direct},
         for_each: {particles.spacing: ["0.02", "0.01", "0.005", "0.0025"]}}
      - {case: cantilever-end-shear, solver: psm_fem, line: "FEM P2, CG+AMG", set: {sweeps: "[]", fem.degree: 2, fem.linear_solver: cg-amg},
         for_each: {particles.spacing: ["0.02", "0.01", "0.005", "0.0025"]}}
      - {case: cantilever-end-shear, solver: psm_fem, line: "FEM P3, direct", set: {sweeps: "[]", fem.degree: 3, fem.linear_solver: direct},
         for_each: {particles.spacing: ["0.02", "0.01", "0.005", "0.0025"]}}
      - {case: cantilever-end-shear, solver: psm_fem, line: "FEM P3, CG+AMG", set: {sweeps: "[]", fem.degree: 3, fem.linear_solver: cg-amg},
         for_each: {particles.spacing: ["0.02", "0.01", "0.005", "0.0025"]}}
    columns: [energy_error_relative, l2_error_relative, point_stress_error, solve_seconds, wall_seconds,
              n_particles, n_dofs, explicit_steps, mpi_init_seconds]
    lines:
      x: solve_seconds
      y: energy_error_relative
      along: particles.spacing
      x_label: solve time [s]
      y_label: relative energy error
      along_label: h [mm]
      along_scale: 1000
      targets: [1.0e-2, 1.0e-3, 1.0e-4]
      cost_to_match: [["FEM P1, direct", "FEM P2, direct"], ["FEM P2, direct", "FEM P3, direct"]]

  - id: speed-error-lame
    title: >-
      the Lame ring (a quarter, a = 5 cm, b = 10 cm, 10 MPa internal pressure, plane strain): the relative energy norm of the error against the solve time, a line per method
      over h, mesh distribution, material rock-38
    repeat: 3
    runs:
      - {case: lame-ring, line: "psm static, exact (P1)", set: {sweeps: "[]", solver.method: static, model.calibration: exact},
         for_each: {particles.spacing: ["0.01", "0.005", "0.0025", "0.00125"]}}
      - {case: lame-ring, line: "psm static, paper", set: {sweeps: "[]", solver.method: static, model.calibration: paper},
         for_each: {particles.spacing: ["0.01", "0.005", "0.0025", "0.00125"]}}
      - {case: lame-ring, line: "psm static, paper-fit8", set: {sweeps: "[]", solver.method: static, model.calibration: paper-fit8},
         for_each: {particles.spacing: ["0.01", "0.005", "0.0025", "0.00125"]}}
      - {case: lame-ring, line: "psm static, dem", set: {sweeps: "[]", solver.method: static, model.calibration: dem},
         for_each: {particles.spacing: ["0.01", "0.005", "0.0025", "0.00125"]}}
      - {case: lame-ring, line: "psm explicit, exact", set: {sweeps: "[]", solver.method: explicit, model.calibration: exact},
         for_each: {particles.spacing: ["0.01", "0.005", "0.0025", "0.00125"]}}
      - {case: lame-ring, solver: psm_fem, line: "FEM P1, direct", set: {sweeps: "[]", fem.degree: 1, fem.linear_solver: direct},
         for_each: {particles.spacing: ["0.01", "0.005", "0.0025", "0.00125"]}}
      - {case: lame-ring, solver: psm_fem, line: "FEM P1, CG+AMG", set: {sweeps: "[]", fem.degree: 1, fem.linear_solver: cg-amg},
         for_each: {particles.spacing: ["0.01", "0.005", "0.0025", "0.00125"]}}
      - {case: lame-ring, solver: psm_fem, line: "FEM P2, direct", set: {sweeps: "[]", fem.degree: 2, fem.linear_solver: direct},
         for_each: {particles.spacing: ["0.01", "0.005", "0.0025", "0.00125"]}}
      - {case: lame-ring, solver: psm_fem, line: "FEM P2, CG+AMG", set: {sweeps: "[]", fem.degree: 2, fem.linear_solver: cg-amg},
         for_each: {particles.spacing: ["0.01", "0.005", "0.0025", "0.00125"]}}
      - {case: lame-ring, solver: psm_fem, line: "FEM P3, direct", set: {sweeps: "[]", fem.degree: 3, fem.linear_solver: direct},
         for_each: {particles.spacing: ["0.01", "0.005", "0.0025", "0.00125"]}}
      - {case: lame-ring, solver: psm_fem, line: "FEM P3, CG+AMG", set: {sweeps: "[]", fem.degree: 3, fem.linear_solver: cg-amg},
         for_each: {particles.spacing: ["0.01", "0.005", "0.0025", "0.00125"]}}
    columns: [energy_error_relative, l2_error_relative, point_stress_error, solve_seconds, wall_seconds,
              n_particles, n_dofs, explicit_steps, mpi_init_seconds]
    lines:
      x: solve_seconds
      y: energy_error_relative
      along: particles.spacing
      x_label: solve time [s]
      y_label: relative energy error
      along_label: h [mm]
      along_scale: 1000
      targets: [1.0e-2, 1.0e-3, 1.0e-4]
      cost_to_match: [["FEM P1, direct", "FEM P2, direct"], ["FEM P2, direct", "FEM P3, direct"]]

  - id: speed-error-disc
    title: >-
      the manufactured disc (R = 0.1 m, plane stress, body force, displacements on the circle): the relative energy norm of the error against the solve time, a line per method
      over h, hex distribution, material rock-38
    repeat: 3
    runs:
      - {case: manufactured-disc, line: "psm static, exact (P1)", set: {sweeps: "[]", solver.method: static, model.calibration: exact},
         for_each: {particles.spacing: ["0.02", "0.01", "0.005", "0.0025"]}}
      - {case: manufactured-disc, line: "psm static, paper", set: {sweeps: "[]", solver.method: static, model.calibration: paper},
         for_each: {particles.spacing: ["0.02", "0.01", "0.005", "0.0025"]}}
      - {case: manufactured-disc, line: "psm static, paper-fit8", set: {sweeps: "[]", solver.method: static, model.calibration: paper-fit8},
         for_each: {particles.spacing: ["0.02", "0.01", "0.005", "0.0025"]}}
      - {case: manufactured-disc, line: "psm static, dem", set: {sweeps: "[]", solver.method: static, model.calibration: dem},
         for_each: {particles.spacing: ["0.02", "0.01", "0.005", "0.0025"]}}
      - {case: manufactured-disc, line: "psm explicit, exact", set: {sweeps: "[]", solver.method: explicit, model.calibration: exact},
         for_each: {particles.spacing: ["0.02", "0.01", "0.005", "0.0025"]}}
      - {case: manufactured-disc, solver: psm_fem, line: "FEM P1, direct", set: {sweeps: "[]", fem.degree: 1, fem.linear_solver: direct},
         for_each: {particles.spacing: ["0.02", "0.01", "0.005", "0.0025"]}}
      - {case: manufactured-disc, solver: psm_fem, line: "FEM P1, CG+AMG", set: {sweeps: "[]", fem.degree: 1, fem.linear_solver: cg-amg},
         for_each: {particles.spacing: ["0.02", "0.01", "0.005", "0.0025"]}}
      - {case: manufactured-disc, solver: psm_fem, line: "FEM P2, direct", set: {sweeps: "[]", fem.degree: 2, fem.linear_solver: direct},
         for_each: {particles.spacing: ["0.02", "0.01", "0.005", "0.0025"]}}
      - {case: manufactured-disc, solver: psm_fem, line: "FEM P2, CG+AMG", set: {sweeps: "[]", fem.degree: 2, fem.linear_solver: cg-amg},
         for_each: {particles.spacing: ["0.02", "0.01", "0.005", "0.0025"]}}
      - {case: manufactured-disc, solver: psm_fem, line: "FEM P3, direct", set: {sweeps: "[]", fem.degree: 3, fem.linear_solver: direct},
         for_each: {particles.spacing: ["0.02", "0.01", "0.005", "0.0025"]}}
      - {case: manufactured-disc, solver: psm_fem, line: "FEM P3, CG+AMG", set: {sweeps: "[]", fem.degree: 3, fem.linear_solver: cg-amg},
         for_each: {particles.spacing: ["0.02", "0.01", "0.005", "0.0025"]}}
    columns: [energy_error_relative, l2_error_relative, point_stress_error, solve_seconds, wall_seconds,
              n_particles, n_dofs, explicit_steps, mpi_init_seconds]
    lines:
      x: solve_seconds
      y: energy_error_relative
      along: particles.spacing
      x_label: solve time [s]
      y_label: relative energy error
      along_label: h [mm]
      along_scale: 1000
      targets: [1.0e-2, 1.0e-3, 1.0e-4]
      cost_to_match: [["FEM P1, direct", "FEM P2, direct"], ["FEM P2, direct", "FEM P3, direct"]]

  # ---- the floors of the approximate calibrations, per distribution (issue 13 part 3) -------
  # The runs of the checks norms.paper.*, norms.paper-fit8.*, norms.dem.* (same overrides, in
  # the same order: the run store shares them) and the exact calibration beside them.

  - id: norms-floors
    title: >-
      the manufactured square (1 m, plane strain): the relative energy error of the exact,
      paper, paper-fit8 and DEM calibrations per distribution at h = 25, 12.5, 6.25, 3.125 mm, psm
      static solve, seed 1
    runs:
      - {case: manufactured-square, line: "exact, hex",
         set: {sweeps: "[]", model.calibration: exact, particles.distribution: hex},
         for_each: {particles.spacing: ["0.025", "0.0125", "0.00625", "0.003125"]}}
      - {case: manufactured-square, line: "exact, grid",
         set: {sweeps: "[]", model.calibration: exact, particles.distribution: grid},
         for_each: {particles.spacing: ["0.025", "0.0125", "0.00625", "0.003125"]}}
      - {case: manufactured-square, line: "exact, mesh",
         set: {sweeps: "[]", model.calibration: exact, particles.distribution: mesh},
         for_each: {particles.spacing: ["0.025", "0.0125", "0.00625", "0.003125"]}}
      - {case: manufactured-square, line: "exact, packed",
         set: {sweeps: "[]", model.calibration: exact, particles.distribution: packed},
         for_each: {particles.spacing: ["0.025", "0.0125", "0.00625", "0.003125"]}}
      - {case: manufactured-square, line: "exact, jitter",
         set: {sweeps: "[]", model.calibration: exact, particles.distribution: jitter},
         for_each: {particles.spacing: ["0.025", "0.0125", "0.00625", "0.003125"]}}
      - {case: manufactured-square, line: "paper, hex",
         set: {sweeps: "[]", model.calibration: paper, particles.distribution: hex},
         for_each: {particles.spacing: ["0.025", "0.0125", "0.00625", "0.003125"]}}
      - {case: manufactured-square, line: "paper, grid",
         set: {sweeps: "[]", model.calibration: paper, particles.distribution: grid},
         for_each: {particles.spacing: ["0.025", "0.0125", "0.00625", "0.003125"]}}
      - {case: manufactured-square, line: "paper, mesh",
         set: {sweeps: "[]", model.calibration: paper, particles.distribution: mesh},
         for_each: {particles.spacing: ["0.025", "0.0125", "0.00625", "0.003125"]}}
      - {case: manufactured-square, line: "paper, packed",
         set: {sweeps: "[]", model.calibration: paper, particles.distribution: packed},
         for_each: {particles.spacing: ["0.025", "0.0125", "0.00625", "0.003125"]}}
      - {case: manufactured-square, line: "paper, jitter",
         set: {sweeps: "[]", model.calibration: paper, particles.distribution: jitter},
         for_each: {particles.spacing: ["0.025", "0.0125", "0.00625", "0.003125"]}}
      - {case: manufactured-square, line: "paper-fit8, hex",
         set: {sweeps: "[]", model.calibration: paper-fit8, particles.distribution: hex},
         for_each: {particles.spacing: ["0.025", "0.0125", "0.00625", "0.003125"]}}
      - {case: manufactured-square, line: "paper-fit8, grid",
         set: {sweeps: "[]", model.calibration: paper-fit8, particles.distribution: grid},
         for_each: {particles.spacing: ["0.025", "0.0125", "0.00625", "0.003125"]}}
      - {case: manufactured-square, line: "paper-fit8, mesh",
         set: {sweeps: "[]", model.calibration: paper-fit8, particles.distribution: mesh},
         for_each: {particles.spacing: ["0.025", "0.0125", "0.00625", "0.003125"]}}
      - {case: manufactured-square, line: "paper-fit8, packed",
         set: {sweeps: "[]", model.calibration: paper-fit8, particles.distribution: packed},
         for_each: {particles.spacing: ["0.025", "0.0125", "0.00625", "0.003125"]}}
      - {case: manufactured-square, line: "paper-fit8, jitter",
         set: {sweeps: "[]", model.calibration: paper-fit8, particles.distribution: jitter},
         for_each: {particles.spacing: ["0.025", "0.0125", "0.00625", "0.003125"]}}
      - {case: manufactured-square, line: "dem, hex",
         set: {sweeps: "[]", model.calibration: dem, particles.distribution: hex},
         for_each: {particles.spacing: ["0.025", "0.0125", "0.00625", "0.003125"]}}
      - {case: manufactured-square, line: "dem, grid",
         set: {sweeps: "[]", model.calibration: dem, particles.distribution: grid},
         for_each: {particles.spacing: ["0.025", "0.0125", "0.00625", "0.003125"]}}
      - {case: manufactured-square, line: "dem, mesh",
         set: {sweeps: "[]", model.calibration: dem, particles.distribution: mesh},
         for_each: {particles.spacing: ["0.025", "0.0125", "0.00625", "0.003125"]}}
      - {case: manufactured-square, line: "dem, packed",
         set: {sweeps: "[]", model.calibration: dem, particles.distribution: packed},
         for_each: {particles.spacing: ["0.025", "0.0125", "0.00625", "0.003125"]}}
      - {case: manufactured-square, line: "dem, jitter",
         set: {sweeps: "[]", model.calibration: dem, particles.distribution: jitter},
         for_each: {particles.spacing: ["0.025", "0.0125", "0.00625", "0.003125"]}}
    columns: [energy_error_relative, l2_error_relative, solve_seconds, n_particles]
    lines:
      x: solve_seconds
      y: energy_error_relative
      along: particles.spacing
      x_label: solve time [s]
      y_label: relative energy error
      along_label: h [mm]
      along_scale: 1000
      targets: [1.0e-2, 5.0e-3]

  # ---- speed against error for the failure load (issue 11 part 6) ------------------------------
  # The explicit driver's peak against the rate-free (event-driven) peak at the same h: a line per
  # driver setting over h, the event-driven driver (error 0, drawn on the floor) and the FEM as
  # the other lines. The 2.5 mm/s, event-driven and FEM runs are dogbone-chain's (same overrides
  # in the same order: the run store shares them). Once each: the explicit runs are the costly ones.
  # The servo at h = 1 mm took 463 s of wall time (load 10 on the 2 cores): only in the full
  # study (label full), the report's has the servo at h = 4 and 2 mm.

  - id: failure-speed-error
    title: >-
      dogbone-tension (paper 3.3), packed D4 seed 1, exact calibration, particle-stress criterion
      (cst-average), G = 0: wall time against the peak force's error relative to the rate-free
      (event-driven) peak at the same h, a line per explicit driver setting (fixed 10, 5, 2.5
      mm/s over h = 4, 2, 1 mm; servo, tolerance 3e-3, over h = 4, 2 mm; from the elastic start at
      0.9 of the first-failure load: servo 3e-3, and servo 1e-3 with the sequential cascade, over
      h = 4, 2, 1 mm), psm on one thread; the FEM (Rankine SLA
      on the same triangles) against the same reference
    runs:
      - case: dogbone-tension
        line: explicit, fixed 10 mm/s
        set: {sweeps: "[]", boundary_conditions.2.vy: "0.01", loading.duration: "0.002"}
        for_each: {particles.spacing: ["0.004", "0.002", "0.001"]}
      - case: dogbone-tension
        line: explicit, fixed 5 mm/s
        set: {sweeps: "[]", boundary_conditions.2.vy: "0.005", loading.duration: "0.004"}
        for_each: {particles.spacing: ["0.004", "0.002", "0.001"]}
      - case: dogbone-tension
        line: explicit, fixed 2.5 mm/s
        set: {sweeps: "[]"}
        for_each: {particles.spacing: ["0.004", "0.002", "0.001"]}
      - case: dogbone-tension
        line: explicit, servo 3e-3
        set: {sweeps: "[]", loading.rate_control: servo}
        for_each: {particles.spacing: ["0.004", "0.002"]}
      - case: dogbone-tension
        line: explicit, servo 3e-3, elastic start 0.9
        set: {sweeps: "[]", loading.rate_control: servo, loading.elastic_start: "0.9"}
        for_each: {particles.spacing: ["0.004", "0.002", "0.001"]}
      - case: dogbone-tension
        line: explicit, servo 1e-3, sequential, elastic start 0.9
        set: {sweeps: "[]", loading.rate_control: servo, loading.servo_tolerance: "1e-3", loading.cascade: sequential, loading.elastic_start: "0.9"}
        for_each: {particles.spacing: ["0.004", "0.002", "0.001"]}
      - case: dogbone-tension
        line: event-driven (the reference)
        set: {sweeps: "[]", solver.method: event-driven}
        for_each:
          particles.spacing: ["0.004", "0.002", "0.001"]
          model.particle_stress: [cst-average]
      - case: dogbone-tension
        solver: psm_fem
        line: FEM Rankine (SLA)
        set: {sweeps: "[]", fem.failure_model: rankine}
        for_each: {particles.spacing: ["0.004", "0.002", "0.001"]}
    columns: [peak_force, peak_force_raw, peak_force_window, explicit_steps, n_events, solve_seconds,
              wall_seconds, n_particles]
    lines:
      x: wall_seconds
      y: peak_force
      along: particles.spacing
      relative_to: event-driven (the reference)
      x_label: wall time [s]
      y_label: peak error vs rate-free
      along_label: h [mm]
      along_scale: 1000
      targets: [5.0e-2, 1.0e-2]
    timeout: 3600

  - id: failure-speed-error-full
    label: full
    title: >-
      dogbone-tension (paper 3.3), packed D4 seed 1, exact calibration, particle-stress criterion
      (cst-average), G = 0: wall time against the peak force's error relative to the rate-free
      (event-driven) peak at the same h (the servo at h = 1 mm as well: 463 s of wall time at load 10), a line per explicit driver setting (fixed 10, 5, 2.5
      mm/s; servo, tolerance 3e-3; from the elastic start at 0.9: servo 3e-3, and servo 1e-3 with
      the sequential cascade) over h = 4, 2, 1 mm, psm on one thread; the FEM (Rankine SLA
      on the same triangles) against the same reference
    runs:
      - case: dogbone-tension
        line: explicit, fixed 10 mm/s
        set: {sweeps: "[]", boundary_conditions.2.vy: "0.01", loading.duration: "0.002"}
        for_each: {particles.spacing: ["0.004", "0.002", "0.001"]}
      - case: dogbone-tension
        line: explicit, fixed 5 mm/s
        set: {sweeps: "[]", boundary_conditions.2.vy: "0.005", loading.duration: "0.004"}
        for_each: {particles.spacing: ["0.004", "0.002", "0.001"]}
      - case: dogbone-tension
        line: explicit, fixed 2.5 mm/s
        set: {sweeps: "[]"}
        for_each: {particles.spacing: ["0.004", "0.002", "0.001"]}
      - case: dogbone-tension
        line: explicit, servo 3e-3
        set: {sweeps: "[]", loading.rate_control: servo}
        for_each: {particles.spacing: ["0.004", "0.002", "0.001"]}
      - case: dogbone-tension
        line: explicit, servo 3e-3, elastic start 0.9
        set: {sweeps: "[]", loading.rate_control: servo, loading.elastic_start: "0.9"}
        for_each: {particles.spacing: ["0.004", "0.002", "0.001"]}
      - case: dogbone-tension
        line: explicit, servo 1e-3, sequential, elastic start 0.9
        set: {sweeps: "[]", loading.rate_control: servo, loading.servo_tolerance: "1e-3", loading.cascade: sequential, loading.elastic_start: "0.9"}
        for_each: {particles.spacing: ["0.004", "0.002", "0.001"]}
      - case: dogbone-tension
        line: event-driven (the reference)
        set: {sweeps: "[]", solver.method: event-driven}
        for_each:
          particles.spacing: ["0.004", "0.002", "0.001"]
          model.particle_stress: [cst-average]
      - case: dogbone-tension
        solver: psm_fem
        line: FEM Rankine (SLA)
        set: {sweeps: "[]", fem.failure_model: rankine}
        for_each: {particles.spacing: ["0.004", "0.002", "0.001"]}
    columns: [peak_force, peak_force_raw, peak_force_window, explicit_steps, n_events, solve_seconds,
              wall_seconds, n_particles]
    lines:
      x: wall_seconds
      y: peak_force
      along: particles.spacing
      relative_to: event-driven (the reference)
      x_label: wall time [s]
      y_label: peak error vs rate-free
      along_label: h [mm]
      along_scale: 1000
      targets: [5.0e-2, 1.0e-2]
    timeout: 3600

  # ---- the elastic sections of the report (issue 13 part 7) -------------------------------------

  - id: table1
    title: >-
      Table 1 (paper 3.2): apparent moduli of the five particle distributions D1-D5 (case
      five-distributions, 10 cm x 20 cm, 1 MPa compression, rock-38, plane strain, seed 1),
      relative errors of E2 and nu2 per distribution and spacing, a column pair per solver and
      calibration (psm static solve; the explicit solver at h = 5 mm)
    runs:
      - case: five-distributions
        line: psm exact
        set: {sweeps: "[]", model.calibration: exact}
        for_each: &five_h
          particles.distribution: [hex, grid, mesh, packed, jitter]
          particles.spacing: ["0.005", "0.0025", "0.00125"]
      - case: five-distributions
        line: psm paper
        set: {sweeps: "[]", model.calibration: paper}
        for_each: *five_h
      - case: five-distributions
        line: psm paper-fit8
        set: {sweeps: "[]", model.calibration: paper-fit8}
        for_each: *five_h
      - case: five-distributions
        line: psm explicit (exact)
        set: {sweeps: "[]", model.calibration: exact, solver.method: explicit}
        for_each:
          particles.distribution: [hex, grid, mesh, packed, jitter]
          particles.spacing: ["0.005"]
    columns: [E2, E2_error, nu2, nu2_error, n_particles, explicit_vs_static, solve_seconds,
              wall_seconds]
    table:
      rows: [particles.distribution, particles.spacing]
      columns: line
      cells: [E2_error, nu2_error]
      row_quantities: [n_particles]
      format: "%.2e"
    facts:
      - {text: "largest |E2 error| of the exact calibration", quantity: E2_error, reduce: max_abs,
         line: psm exact, format: "%.1e"}
      - {text: "largest |nu2 error| of the exact calibration", quantity: nu2_error, reduce: max_abs,
         line: psm exact, format: "%.1e"}
      - {text: "largest |E2 error| of the paper calibration", quantity: E2_error, reduce: max_abs,
         line: psm paper, format: "%.4f"}
      - {text: "largest |nu2 error| of the paper calibration", quantity: nu2_error, reduce: max_abs,
         line: psm paper, format: "%.4f"}
      - {text: "largest |E2 error| of paper-fit8", quantity: E2_error, reduce: max_abs,
         line: psm paper-fit8, format: "%.1e"}
      - {text: "largest |nu2 error| of paper-fit8", quantity: nu2_error, reduce: max_abs,
         line: psm paper-fit8, format: "%.1e"}
      - {text: "largest max abs(u_explicit - u_static) / max abs(u_static) over the five distributions (h = 5 mm, exact calibration, local damping 0.7)",
         quantity: explicit_vs_static, reduce: max, line: "psm explicit (exact)", format: "%.1e"}

  - id: elastic-block
    title: >-
      elastic-block (paper 3.1, Fig. 10): 18 cm x 17.32 cm, hex lattice h = 2 cm, bottom fixed,
      1 MPa compression on top, psm static solve against the CST FEM on the same mesh, per
      calibration
    runs:
      - {case: elastic-block, line: exact, set: {sweeps: "[]", model.calibration: exact}}
      - {case: elastic-block, line: paper, set: {sweeps: "[]", model.calibration: paper}}
      - {case: elastic-block, line: paper-fit8, set: {sweeps: "[]", model.calibration: paper-fit8}}
    columns: [ux_max_diff_rel, ux_rms_diff_rel, n_particles, n_triangles]
    table:
      rows: [line]
      cells: [ux_max_diff_rel, ux_rms_diff_rel]
      format: "%.2e"
    export: [field.csv]

  # ---- the refinement study of the hard cases ---------------------------------------------------
  # The runs of the checks hard.refinement.* where they share h (same overrides, same order).

  - id: hard-refinement
    title: >-
      hard-refinement: the dog-bone peak against h (packed D4, exact calibration, particle-stress
      criterion, psm explicit 2.5 mm/s on one thread; psm_fem Rankine SLA on the same meshes,
      crack band where G_ft > 0), G_ft = 0 and 10 J/m^2
    runs:
      - case: hard-refinement
        line: particle-spring, G_ft = 0
        set: {material.tensile_fracture_energy: "0"}
        for_each: &refine_h {particles.spacing: ["0.004", "0.003", "0.002", "0.0015", "0.001"]}
      - case: hard-refinement
        line: particle-spring, G_ft = 10 J/m2 (Eq. 30)
        set: {material.tensile_fracture_energy: "10"}
        for_each: *refine_h
      - case: hard-refinement
        solver: psm_fem
        line: FEM Rankine, G_ft = 0
        set: {material.tensile_fracture_energy: "0"}
        for_each: *refine_h
      - case: hard-refinement
        solver: psm_fem
        line: FEM Rankine crack band, G_ft = 10 J/m2
        set: {material.tensile_fracture_energy: "10"}
        for_each: *refine_h
    columns: [peak_force, n_particles, n_events, wall_seconds, solve_seconds]
    table:
      rows: [particles.spacing]
      columns: line
      cells: [peak_force]
      scale: 1.0e-3
      format: "%.2f"
    timeout: 3600
