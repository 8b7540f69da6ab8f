# Declared acceptance checks. Each: a one-line requirement ("shall ..."), its runs (case, solver,
# overrides `set`, one run per value of `for_each`), the quantity read from each run's
# summary.json, one comparison (`expect`: at_most, at_least, between [lo, hi], near +
# rel_tol/abs_tol, greater_than/less_than a reference run's quantity times a factor, or
# fails_with), and where the expected value comes from (`source`). Bounds say something: a
# round-off quantity is bounded near round-off, an approximation from both sides. Label quick: part of the README's test command; full: the paper's
# sizes, run with `ctest --test-dir build -L full` or `psm_verify run --label full`.
checks:
  - id: table1.exact.E2
    requirement: the exact calibration shall reproduce E2 to round-off (1e-9 relative) on every distribution
    label: quick
    case: five-distributions
    set: {model.calibration: exact}
    for_each: {particles.distribution: [hex, grid, mesh, packed, jitter]}
    quantity: E2_error
    expect: {at_most: 1.0e-9}
    source: "case header: E2 = E/(1-nu^2) = 40.1225 GPa for a uniform state (Eq. 17); measured <= 1e-13"

  - id: table1.exact.nu2
    requirement: the exact calibration shall reproduce nu2 to round-off (1e-9 relative) on every distribution
    label: quick
    case: five-distributions
    set: {model.calibration: exact}
    for_each: {particles.distribution: [hex, grid, mesh, packed, jitter]}
    quantity: nu2_error
    expect: {at_most: 1.0e-9}
    source: "case header: nu2 = nu/(1-nu) = 0.29870 (Eq. 17); measured <= 2e-14"

  - id: table1.paper.within-4-percent
    requirement: the paper's calibration (Eq. 15/16) shall be approximate (E2 off by more than 1e-4) and keep E2 within the paper's 4 % on the distributions with acute triangles
    label: quick
    case: five-distributions
    set: {model.calibration: paper}
    for_each: {particles.distribution: [hex, mesh, packed, jitter]}
    quantity: E2_error
    expect: {between: [1.0e-4, 0.04]}
    source: "paper section 3.2: < 4 % in the worst case; measured 0.14 % (hex) to 0.96 % (packed); Eq. 16 is exact only on equilateral triangles"

  - id: table1.paper.grid-beyond-4-percent
    requirement: on the right-triangle grid the paper's calibration shall miss E2 by more than the paper's 4 % (and less than 8 %), the finding the report states
    label: quick
    case: five-distributions
    set: {model.calibration: paper, particles.distribution: grid}
    quantity: E2_error
    expect: {between: [0.04, 0.08]}
    source: "measured 5.8 % at h = 5 mm and 1.25 mm: Eq. 16 is far from the CST on right triangles (docs/spring-model.md); the paper reports < 4 % for its five distributions"

  - id: table1.explicit-equals-static
    requirement: the damped explicit solver shall agree with the static solve within 1e-6 (relative) on every distribution
    label: quick
    case: five-distributions
    set: {solver.method: explicit}
    for_each: {particles.distribution: [hex, grid, mesh, packed, jitter]}
    quantity: explicit_vs_static
    expect: {at_most: 1.0e-6}
    source: "the static solution is the explicit solver's oracle; equilibrium tolerance 1e-9 on the unbalanced-force ratio, measured <= 5.3e-8"

  - id: elastic-block.exact-equals-cst
    requirement: on the 190-triangle block the exact calibration shall give the CST FEM's u_x to round-off (1e-10 of max |u_x|)
    label: quick
    case: elastic-block
    set: {model.calibration: exact}
    quantity: ux_max_diff_rel
    expect: {at_most: 1.0e-10}
    source: "docs/spring-model.md: the exact calibration equals t A B^T D B on every triangle"

  - id: elastic-block.paper-differs-from-cst
    requirement: the paper calibration shall differ from the CST on the block by 1 % to 5 % of max |u_x| (approximate on its 30-60-90 half triangles, "agreeable" as the paper says)
    label: quick
    case: elastic-block
    set: {model.calibration: paper}
    quantity: ux_max_diff_rel
    expect: {between: [0.01, 0.05]}
    source: "paper Fig. 10 (agreeable); Eq. 16 is exact on equilateral triangles only; measured 3.2 %"

  - id: table1.exact.E2.fine
    requirement: the exact calibration shall reproduce E2 to round-off (1e-9) at h = 1.25 mm on every distribution
    label: full
    case: five-distributions
    set: {model.calibration: exact, particles.spacing: "0.00125"}
    for_each: {particles.distribution: [hex, grid, mesh, packed, jitter]}
    quantity: E2_error
    expect: {at_most: 1.0e-9}
    source: "case header: E2 = E/(1-nu^2)"

  # ---- hard cases (docs/cases.md): numerical stability ----------------------------------------
  - id: hard.slivers.static
    requirement: on a mesh of 3-degree slivers the exact calibration shall still reproduce E2 to round-off (1e-9, static solve)
    label: quick
    case: hard-slivers
    quantity: E2_error
    expect: {at_most: 1.0e-9}
    source: "case header: uniform state, the exact calibration equals the CST on any triangle (measured 6.1e-13)"

  - id: hard.slivers.explicit-viscous
    requirement: on the 3-degree sliver mesh the explicit solver with viscous (Underwood) damping shall reach the static solution within 1e-6, no NaN
    label: quick
    case: hard-slivers
    set: {solver.method: explicit, solver.explicit.damping: viscous, solver.explicit.damping_coefficient: "0.9"}
    quantity: explicit_vs_static
    expect: {at_most: 1.0e-6}
    source: "the static solve is the oracle (measured 6.4e-8 after 124 800 steps, 4.9 s)"

  - id: hard.slivers.explicit-local-stalls
    requirement: on the 3-degree sliver mesh the explicit solver with local (Cundall) damping shall stop at max_steps with a clear message naming the residual, not loop or return a wrong answer
    label: full
    case: hard-slivers
    set: {solver.method: explicit}
    quantity: status
    expect: {fails_with: "did not reach equilibrium"}
    source: "measured: unbalanced-force ratio 1.4e-5 after 2e6 steps with alpha = 0.7 (viscous damping converges, check above)"

  - id: hard.incompressible.static
    requirement: at nu = 0.49 (plane strain) the exact calibration shall reproduce nu2 to round-off (1e-9) on every distribution
    label: quick
    case: five-distributions
    set: {material.poissons_ratio: "0.49"}
    for_each: {particles.distribution: [hex, grid, mesh, packed, jitter]}
    quantity: nu2_error
    expect: {at_most: 1.0e-9}
    source: "Eq. 17: nu2 = nu/(1-nu) = 0.96078; a uniform state does not lock (measured <= 2.2e-14)"

  - id: hard.incompressible.explicit
    requirement: at nu = 0.49 the damped explicit solver shall converge to the static solution within 1e-6
    label: quick
    case: five-distributions
    set: {material.poissons_ratio: "0.49", solver.method: explicit}
    quantity: explicit_vs_static
    expect: {at_most: 1.0e-6}
    source: "the static solve is the oracle (measured 4.9e-8)"

  - id: hard.time-step.stable
    requirement: below the estimated critical step (0.5 to 0.95 of it) the explicit solver shall be stable and reach the static solution within 1e-6
    label: quick
    case: five-distributions
    set: {solver.method: explicit, solver.explicit.damping: viscous, solver.explicit.damping_coefficient: "0.9"}
    for_each: {solver.explicit.time_step_safety: ["0.5", "0.8", "0.95"]}
    quantity: explicit_vs_static
    expect: {at_most: 1.0e-6}
    source: "central differences are stable below 2/sqrt(lambda_max); the Lanczos estimate bounds lambda_max from above (measured 1.0e-7 at all three)"

  - id: hard.time-step.guard
    requirement: above the estimated critical step (1.05 of it) the explicit solver shall notice the growth and stop with a clear message, never a NaN
    label: quick
    case: five-distributions
    set: {solver.method: explicit, solver.explicit.damping: viscous, solver.explicit.damping_coefficient: "0.9", solver.explicit.time_step_safety: "1.05"}
    quantity: status
    expect: {fails_with: "unstable at step"}
    source: "foundation issue: the stability guard"

  - id: hard.contrast.reuss-bound
    requirement: with an inclusion 1000x stiffer than the matrix the particle-spring solve shall stay above the Reuss (complementary-energy) bound of E2
    label: quick
    case: hard-stiffness-contrast
    quantity: E2_over_reuss
    expect: {at_least: 1.0}
    source: "case header: uniform stress is statically admissible, so E2 >= 1/((1-f)/E2_m + f/E2_i) (44.5 GPa; measured 46.66 GPa)"

  - id: hard.contrast.reuss-bound.fem
    requirement: the FEM on the contrast-1000 block shall stay above the same Reuss bound
    label: quick
    case: hard-stiffness-contrast
    solver: psm_fem
    quantity: E2_over_reuss
    expect: {at_least: 1.0}
    source: "case header: minimum complementary energy; a displacement FEM is stiffer still"

  - id: hard.contrast.cross-check
    requirement: at stiffness contrast 1000 the FEM (direct solver) and the particle-spring static solve on the same mesh shall give the same E2 within 1e-8
    label: quick
    case: hard-stiffness-contrast
    solver: psm_fem
    quantity: E2
    expect:
      near: reference
      rel_tol: 1.0e-8
      reference: {case: hard-stiffness-contrast, solver: psm}
    source: "docs/spring-model.md: the exact calibration is the CST on every triangle, whatever its material"

  - id: hard.contrast.cg-amg
    requirement: at stiffness contrast 1000 the FEM's iterative solver (CG + AMG) shall reach the direct solution's E2 within 1e-6
    label: quick
    case: hard-stiffness-contrast
    solver: psm_fem
    set: {fem.linear_solver: cg-amg}
    quantity: E2
    expect:
      near: reference
      rel_tol: 1.0e-6
      reference: {case: hard-stiffness-contrast, solver: psm}
    source: "the direct solve is the oracle; contrast degrades the conditioning, not the answer"

  - id: fem.mpi.contrast.2-ranks
    requirement: the FEM on 2 MPI ranks (a METIS partition, CG + AMG) shall give the serial direct run's E2 on the contrast-1000 block within 1e-8
    label: quick
    case: hard-stiffness-contrast
    solver: psm_fem
    set: {fem.linear_solver: cg-amg}
    ranks: 2
    quantity: E2
    expect:
      near: reference
      rel_tol: 1.0e-8
      reference: {case: hard-stiffness-contrast, solver: psm_fem}
    source: "reference_fem/README.md: the answer does not depend on the number of ranks; CG stops at a relative residual of 1e-12 (measured 1.0e-12)"

  - id: fem.mpi.contrast.4-ranks
    requirement: the FEM on 4 MPI ranks (oversubscribed on 2 cores) shall give the serial direct run's nu2 on the contrast-1000 block within 1e-8
    label: quick
    case: hard-stiffness-contrast
    solver: psm_fem
    set: {fem.linear_solver: cg-amg}
    ranks: 4
    quantity: nu2
    expect:
      near: reference
      rel_tol: 1.0e-8
      reference: {case: hard-stiffness-contrast, solver: psm_fem}
    source: "reference_fem/README.md: cell k is triangle k on any number of ranks; a wrong cell-to-triangle map gives 14 % (measured 3.9e-13)"

  - id: fem.mpi.failure-refused
    requirement: the FEM shall refuse the Rankine sequentially linear analysis on 2 MPI ranks (it is serial) with a message naming the key, exit 2
    label: quick
    case: tension-bar
    solver: psm_fem
    set: {fem.failure_model: rankine}
    ranks: 2
    quantity: peak_force
    expect: {fails_with: "fem.failure_model = rankine: runs on one MPI rank only"}
    source: "reference_fem/README.md, What is refused: Mohr-Coulomb and Rankine run on one rank only"

  - id: hard.contrast.explicit
    requirement: at stiffness contrast 1000 the damped explicit solver (its step set by the stiff inclusion) shall still converge to the static solution within 1e-6
    label: quick
    case: hard-stiffness-contrast
    set: {solver.method: explicit}
    quantity: explicit_vs_static
    expect: {at_most: 1.0e-6}
    source: "the static solve is the oracle (measured 3.0e-8 after 8.99e5 steps, 16 s)"

  - id: hard.snap-back.peak
    requirement: on the long brittle bar the particle-spring solver shall reach the uniform-stress peak sigma_t W t = 75 kN within 0.5 %
    label: quick
    case: hard-snap-back
    quantity: peak_force
    expect: {near: 75000, rel_tol: 0.005}
    source: "case header: uniform stress until the first crack (measured 74.97 kN)"

  - id: hard.snap-back.servo.peak
    requirement: with servo rate control (loading.rate_control servo, tolerance 3e-3) the explicit peak on the long brittle bar shall be the uniform-stress peak sigma_t W t = 75 kN within 0.5 %
    label: quick
    case: hard-snap-back
    set: {loading.rate_control: servo}
    quantity: peak_force
    expect: {near: 75000, rel_tol: 0.005}
    source: "case header: uniform stress until the first crack; the servo holds the loading from the first break (measured 74.969 kN, -0.04 %, 112 477 steps)"

  - id: failure.explicit.servo.dogbone-peak
    requirement: with servo rate control (tolerance 3e-3) the explicit dog-bone peak at h = 2 mm shall be the rate-free (event-driven) peak within 1 %
    label: quick
    case: dogbone-tension
    set: {sweeps: "[]", particles.spacing: "0.002", loading.rate_control: servo}
    quantity: peak_force
    expect:
      near: reference
      rel_tol: 0.01
      reference: {case: dogbone-tension, set: {sweeps: "[]", particles.spacing: "0.002", solver.method: event-driven}}
    source: "docs/failure.md, Rate control (measured 67.33 against 67.49 kN, -0.24 %; at the fixed 2.5 mm/s 70.56 kN, +4.5 %)"

  - id: failure.explicit.sequential.dogbone-peak
    requirement: with the elastic start (0.9), servo rate control (tolerance 1e-3) and the sequential cascade the explicit dog-bone peak at h = 2 mm shall be the rate-free (event-driven) peak within 1 %
    label: quick
    case: dogbone-tension
    set: {sweeps: "[]", particles.spacing: "0.002", loading.rate_control: servo, loading.servo_tolerance: "1e-3", loading.cascade: sequential, loading.elastic_start: "0.9"}
    quantity: peak_force
    expect:
      near: reference
      rel_tol: 0.01
      reference: {case: dogbone-tension, set: {sweeps: "[]", particles.spacing: "0.002", solver.method: event-driven}}
    source: "docs/failure.md, Cascade (measured 67.32 against 67.49 kN, -0.26 %, 105 001 steps, particles in the order of first use; 67.60, +0.16 %, along their own curve; at h = 1 mm 62.48 against 62.67 kN, -0.30 %, where the simultaneous cascade gives +1.4 % at the same tolerance)"

  - id: failure.explicit.elastic-start.ucs-peak
    requirement: started at 0.9 of the first-failure load from the static state, the explicit UCS peak at h = 2 mm (psi = 20 deg, servo 3e-3) shall be the Mohr-Coulomb strength 2 c tan(45 + phi/2) = 10.392 MPa within 1 %, through the drop to 80 % of it
    label: quick
    case: ucs-compression
    set: {sweeps: "[]", particles.spacing: "0.002", material.sliding_friction_angle: "20", loading.rate_control: servo, loading.elastic_start: "0.9", loading.stop_after_drop: "0.8"}
    quantity: peak_stress
    expect: {near: 10.392304845e6, rel_tol: 0.01}
    source: "docs/failure.md, Elastic start (measured 10.3934 MPa, +0.011 %, 694 steps; from rest 10.321 MPa, -0.69 %, 307 490 steps)"

  - id: hard.snap-back.drop
    requirement: under displacement control the snap-back shall show as a vertical drop, the run ending past the peak within 5 % more displacement
    label: quick
    case: hard-snap-back
    quantity: final_displacement_ratio
    expect: {between: [1.0, 1.05]}
    source: "case header: U = 1.12 J/m stored, G_ft W = 0 needed; the post-peak branch turns back (measured 1.0099)"

  - id: hard.snap-back.drop-force
    requirement: under displacement control the snap-back shall end with the force below 5 % of the peak (a bar that never cracks ends at its peak and fails this)
    label: quick
    case: hard-snap-back
    quantity: final_force_ratio
    expect: {at_most: 0.05}
    source: "case header: the bar breaks through in one drop (loading.stop_after_drop = 0.05 ends the run at the first sample below 5 %)"

  - id: hard.snap-back.energy
    requirement: through the snap-back the total energy (kinetic + strain) shall never exceed the work put in, and the stability guard shall not fire
    label: quick
    case: hard-snap-back
    quantity: max_energy_ratio
    expect: {at_most: 1.0}
    source: "energy balance: a crack releases stored energy, it creates none (measured 0.995)"

  - id: hard.snap-back.fem
    requirement: the FEM's sequentially linear analysis shall trace the snap-back, its curve returning to less than half the peak's displacement
    label: quick
    case: hard-snap-back
    solver: psm_fem
    quantity: snap_back_ratio
    expect: {at_most: 0.5}
    source: "case header: SLA is not displacement-controlled; with G_ft = 0 the bar unloads elastically while the crack crosses it (measured 0.12)"

  - id: hard.refinement.fem.brittle
    requirement: with G_ft = 0 the FEM's dog-bone peak shall converge with h (smooth fillets, finite stress concentration), h = 1 mm within 3 % of h = 1.5 mm
    label: quick
    case: hard-refinement
    solver: psm_fem
    set: {material.tensile_fracture_energy: "0", particles.spacing: "0.001"}
    quantity: peak_force
    expect:
      near: reference
      rel_tol: 0.03
      reference: {case: hard-refinement, solver: psm_fem, set: {material.tensile_fracture_energy: "0", particles.spacing: "0.0015"}}
    source: "case header (measured 59.95, 57.69, 57.22, 58.14, 56.78 kN at h = 4 ... 1 mm)"

  - id: hard.refinement.fem.crack-band
    requirement: with G_ft = 10 J/m^2 the FEM's crack-band peak shall converge with h, h = 1 mm within 1 % of h = 1.5 mm
    label: quick
    case: hard-refinement
    solver: psm_fem
    set: {material.tensile_fracture_energy: "10", particles.spacing: "0.001"}
    quantity: peak_force
    expect:
      near: reference
      rel_tol: 0.01
      reference: {case: hard-refinement, solver: psm_fem, set: {material.tensile_fracture_energy: "10", particles.spacing: "0.0015"}}
    source: "crack band: the softening is regularised by the element size (measured 71.73, 68.00, 67.29, 67.12, 67.40 kN)"

  - id: hard.refinement.psm.brittle
    requirement: with G_ft = 0 the particle-spring dog-bone peak shall converge with h, h = 1 mm within 2 % of h = 1.5 mm
    label: quick
    case: hard-refinement
    set: {material.tensile_fracture_energy: "0", particles.spacing: "0.001"}
    quantity: peak_force
    expect:
      near: reference
      rel_tol: 0.02
      reference: {case: hard-refinement, set: {material.tensile_fracture_energy: "0", particles.spacing: "0.0015"}}
    source: "case header (measured 70.82, 70.38, 70.00, 67.38, 67.07 kN at h = 4 ... 1 mm)"

  - id: hard.refinement.psm.energy-condition-never-met
    requirement: with G_ft = 10 J/m^2 and G_fc = 0 no pair shall break in tension by Eq. 30 at any spacing (sigma_1 eps_1 d/2 stays far below G_ft; shear, Eq. 31, comes first)
    label: quick
    case: hard-refinement
    set: {material.tensile_fracture_energy: "10"}
    for_each: {particles.spacing: ["0.004", "0.003", "0.002", "0.0015", "0.001"]}
    quantity: broken_tension
    expect: {at_most: 0}
    source: "case header: Eq. 30 needs sigma_1 > sqrt(2 G E'/d) = 9.5 sigma_t at d = 1 mm, Eq. 31 (shear) is met first at 3.46 MPa"

  - id: hard.refinement.psm.shear-cap
    requirement: with G_ft = 10 J/m^2 and G_fc = 0 the particle-spring peak shall stay below the Mohr-Coulomb cap 2c/tan(45 + phi/2) W t = 86.6 kN at every spacing
    label: quick
    case: hard-refinement
    set: {material.tensile_fracture_energy: "10"}
    for_each: {particles.spacing: ["0.004", "0.003", "0.002", "0.0015", "0.001"]}
    quantity: peak_force
    expect: {at_most: 86603}
    source: "Eq. 31 in uniaxial tension (sigma_3 = 0): sigma_1 = 2c/tan(pi/4 + phi/2) = 3.464 MPa on the 25 mm gauge (measured 79.9-83.4 kN)"

  # ---- the FEM reference (reference_fem/) --------------------------------------------------
  - id: fem.ucs.peak
    requirement: the FEM with Mohr-Coulomb (phi = 30 deg, c = 3 MPa) shall reach the UCS peak 2c tan(45 + phi/2) = 10.392 MPa within 0.1 % (h = 5 mm)
    label: quick
    case: ucs-compression
    solver: psm_fem
    set: {particles.spacing: "0.005"}
    quantity: peak_stress
    expect: {near: 10.392304845e6, rel_tol: 0.001}
    source: "case header: sigma_c = 2 c tan(pi/4 + phi/2), uniform stress, plane strain (paper Eq. 35)"

  - id: fem.ucs.peak.full
    requirement: the FEM shall reach the UCS peak 10.392 MPa within 0.1 % at the paper's size (h = 1.4 mm)
    label: full
    case: ucs-compression
    solver: psm_fem
    quantity: peak_stress
    expect: {near: 10.392304845e6, rel_tol: 0.001}
    source: "case header: sigma_c = 2 c tan(pi/4 + phi/2) (paper Eq. 35)"

  - id: fem.tension-bar.peak
    requirement: the FEM with the Rankine model shall give the straight bar's peak force sigma_t x A within 1e-6
    label: quick
    case: tension-bar
    solver: psm_fem
    quantity: peak_force
    expect: {near: 75000, rel_tol: 1.0e-6}
    source: "case header: F = sigma_t W t = 3 MPa x 0.025 m x 1 m; the first SLA event is exact for uniform stress (measured 1.4e-14)"

  - id: fem.cross-check.E2
    requirement: the FEM on the particle solver's mesh shall give the particle solver's E2 (exact calibration) within 1e-8 relative on every distribution
    label: quick
    case: five-distributions
    solver: psm_fem
    for_each: {particles.distribution: [hex, grid, mesh, packed, jitter]}
    quantity: E2
    expect:
      near: reference
      rel_tol: 1.0e-8
      reference: {case: five-distributions, solver: psm}
    source: "the same mesh gives the same stiffness (docs/spring-model.md: exact calibration = CST)"

  # ---- failure studies (dogbone-tension, paper section 3.3) ------------------------------------
  - id: dogbone.stiffness.psm-equals-fem
    requirement: the particle-stress variant's elastic stiffness shall equal the FEM's on the dog-bone within 1 % (exact calibration = CST)
    label: quick
    case: dogbone-tension
    set: {particles.spacing: "0.002"}
    quantity: elastic_stiffness
    expect:
      near: reference
      rel_tol: 0.01
      reference: {case: dogbone-tension, solver: psm_fem, set: {particles.spacing: "0.002", fem.failure_model: rankine}}
    source: "paper Fig. 14: variants 1, 2, 5 match the FEM in the elastic part (measured 8.428 against 8.428 GN/m per m)"

  - id: dogbone.stiffness.dem-softer
    requirement: the conventional DEM variant (normal and tangential springs only) shall be softer than the exact calibration, by at least 1 %
    label: quick
    case: dogbone-tension
    set: {particles.spacing: "0.002", model.calibration: dem, model.criterion: conventional}
    quantity: elastic_stiffness
    expect:
      less_than: 0.99
      reference: {case: dogbone-tension, set: {particles.spacing: "0.002"}}
    source: "paper Fig. 14: variant 3 too soft (reproduced, but only by 1.7 %: 8.285 against 8.428 GN/m)"

  - id: dogbone.rate.halving
    requirement: halving the loading rate from 2.5 to 1.25 mm/s shall change the dog-bone peak by less than 3 %
    label: quick
    case: dogbone-tension
    set: {particles.spacing: "0.002", boundary_conditions.2.vy: "0.00125", loading.duration: "0.016"}
    quantity: peak_force
    expect:
      near: reference
      rel_tol: 0.03
      reference: {case: dogbone-tension, set: {particles.spacing: "0.002"}}
    source: "measured 69.26 / 70.00 kN (-1.1 %) at h = 2 mm, -2.9 % at 0.9 mm; the 1 % rate independence of the failure issue is not met"

  # ---- failure in the quasi-static limit: the event-driven driver (docs/failure.md) ------------
  # These measure the method, not the loading rate: the event-driven (sequentially linear)
  # analysis has no rate. The FEM reference is its Rankine sequentially linear analysis on the
  # same triangles (its peak: the load at which its largest element sigma_1 reaches sigma_t).
  - id: failure.event-driven.element-equals-fem
    requirement: with the FEM's own stress measure (element) the event-driven dog-bone peak shall equal the FEM's Rankine peak on the same mesh within 1e-4 at h = 4, 2 and 1 mm
    label: quick
    case: dogbone-tension
    set: {sweeps: "[]", solver.method: event-driven, model.particle_stress: element}
    for_each: {particles.spacing: ["0.004", "0.002", "0.001"]}
    quantity: peak_force
    expect:
      near: reference
      rel_tol: 1.0e-4
      reference: {case: dogbone-tension, solver: psm_fem, set: {sweeps: "[]", fem.failure_model: rankine}}
    source: "an identity between two codes: the exact calibration is the CST, so the elastic fields agree and the first break is the FEM's first crack (measured 5e-8: 59946.66 / 57222.62 / 56777.95 N); the paper has its variant 1 12 % below the FEM"

  - id: failure.event-driven.cst-average.converges-to-fem
    requirement: with the paper's stress averaging (cst-average) the event-driven dog-bone peak shall approach the FEM's under refinement, its gap shrinking at an observed order of at least 0.3 from h = 2 to 1 to 0.5 mm
    label: full
    case: dogbone-tension
    set: {sweeps: "[]", solver.method: event-driven}
    for_each: {particles.spacing: ["0.002", "0.001", "0.0005"]}
    quantity: peak_force
    expect:
      rate: [0.3, 3.0]
      reference: {case: dogbone-tension, solver: psm_fem, set: {sweeps: "[]", fem.failure_model: rankine}}
    source: "stress smoothing over a particle (~h) and stable growth from the damaged triangles' leftover stress both vanish with h (measured gaps +17.9 % at 2 mm, +10.4 % at 1 mm); the paper reports 12 % at its one size"

  - id: failure.event-driven.intact-average.converges-to-fem
    requirement: with the damaged triangles left out of the particle average (intact-average) the event-driven dog-bone peak shall approach the FEM's under refinement, at an observed order of at least 0.3 from h = 4 to 2 to 1 mm
    label: quick
    case: dogbone-tension
    set: {sweeps: "[]", solver.method: event-driven, model.particle_stress: intact-average}
    for_each: {particles.spacing: ["0.004", "0.002", "0.001"]}
    quantity: peak_force
    expect:
      rate: [0.3, 3.0]
      reference: {case: dogbone-tension, solver: psm_fem, set: {sweeps: "[]", fem.failure_model: rankine}}
    source: "without the damaged triangles' leftover stress the peak is the first break, whose excess is the particle average's smoothing (measured gaps +14.3 %, +8.0 %, +5.3 %: orders 0.83, 0.61)"

  - id: failure.explicit.first-break-equals-static
    requirement: the explicit dog-bone run's first break shall come at the static prediction (the event-driven first event) within 1 %
    label: quick
    case: dogbone-tension
    set: {sweeps: "[]", particles.spacing: "0.002"}
    quantity: first_break_force
    expect:
      near: reference
      rel_tol: 0.01
      reference: {case: dogbone-tension, set: {sweeps: "[]", particles.spacing: "0.002", solver.method: event-driven}}
    source: "the elastic field before the first break is static up to the loading rate's small inertia (measured 60.92 against 61.39 kN, -0.77 %)"

  - id: failure.snap-back.event-driven.peak
    requirement: on the long brittle bar the event-driven peak shall be the uniform-stress peak sigma_t W t = 75 kN within 1e-6
    label: quick
    case: hard-snap-back
    set: {solver.method: event-driven}
    quantity: peak_force
    expect: {near: 75000, rel_tol: 1.0e-6}
    source: "case header: uniform stress until the first break, exactly (measured 74999.98 N: the ground tie of 1e-12 per dof)"

  - id: failure.snap-back.event-driven.peak-is-the-first-event
    requirement: on the long brittle bar the event-driven force shall drop from the first event on (the snap-back starts at the first break)
    label: quick
    case: hard-snap-back
    set: {solver.method: event-driven}
    quantity: peak_event
    expect: {near: 1, abs_tol: 0.5}
    source: "case header: G_ft = 0, nothing holds a crack once it starts (measured: 9 events, forces 75.0, 60.5, 64.6, 53.8 ... 14.6 kN, then 0)"

  - id: failure.snap-back.event-driven.breaks-through
    requirement: on the long brittle bar the event-driven run shall end with the force below 5 % of the peak (the crack crosses the bar)
    label: quick
    case: hard-snap-back
    set: {solver.method: event-driven}
    quantity: final_force_ratio
    expect: {at_most: 0.05}
    source: "case header (measured 1.4e-8: the separated bar carries only its ground ties)"

  - id: failure.conventional.first-break-by-hand
    requirement: under the conventional criterion (Eq. 18) the bar's first break shall come at the load its vertical springs predict by hand, sigma_t W t (sqrt 5 / 3)(1 - 2 nu)/(1 - nu)^2 = 50.914 kN, within 1e-6
    label: quick
    case: hard-snap-back
    set: {solver.method: event-driven, model.criterion: conventional}
    quantity: first_break_force
    expect: {near: 50914.01, rel_tol: 1.0e-6}
    source: "docs/failure.md: on the right-isosceles grid a vertical edge has kn = t D11 (two legs, cot 45 = 1) and A_c = t h sqrt(5)/3, so fn/A_c = (3/sqrt 5) D11 eps = (3/sqrt 5)(1 - nu)^2/(1 - 2 nu) sigma = 1.473 sigma (the diagonals carry none: cot 90 = 0); the paper has the conventional criterion break late"

  - id: failure.ucs.rate-free-peak
    requirement: in uniaxial compression the event-driven peak shall be the Mohr-Coulomb strength 2 c tan(45 + phi/2) = 10.392 MPa within 1e-6 for every sliding friction angle psi from 10 to 30 degrees
    label: quick
    case: ucs-compression
    set: {sweeps: "[]", solver.method: event-driven, particles.spacing: "0.0028", loading.stop_after_drop: "0.9"}
    for_each: {material.sliding_friction_angle: ["10", "20", "30"]}
    quantity: peak_stress
    expect: {near: 10.392304845e6, rel_tol: 1.0e-6}
    source: "paper Eq. 35; under uniform stress every pair reaches Eq. 31 at once, and psi acts only after the first break (measured 10.392 MPa at the first event for all three); the paper's psi trend (its Fig. 19) is a loading-rate effect (docs/failure.md)"

  # ---- scenes a user writes: general domains, pressures, point forces, probes ----------
  - id: brazilian-disc.splitting-load
    requirement: the disc between frictionless rigid platens shall split at Hondros' load for a pressure on arcs of +-5 deg, P = sigma_t pi D t alpha / (2 (sin 2 alpha - alpha)) = 238.03 kN, within 5 % on the five distributions (event-driven, h = 2 mm)
    label: quick
    case: brazilian-disc
    for_each: {particles.distribution: [mesh, hex, packed, jitter, grid]}
    quantity: peak_force
    expect: {near: 238030, rel_tol: 0.05}
    source: "cases/brazilian-disc.yaml; measured 242.8 (mesh), 244.4 (hex), 247.5 (packed), 244.5 (jitter), 247.9 kN (grid) at h = 2 mm, 241.8 to 245.5 kN at 1.5 mm: the rigid platen loads the arc's ends more than a uniform pressure, and the criterion reads a patch-averaged particle stress"

  - id: lame-ring.inner-radial
    requirement: on the quarter ring under internal pressure the mean radial displacement of the bore shall be Lame's u_r(a) within 1 % on three distributions
    label: quick
    case: lame-ring
    for_each: {particles.distribution: [mesh, hex, packed]}
    quantity: u_inner_radial
    expect: {near: 2.44921052631579e-5, rel_tol: 0.01}
    source: "case header: u_r(a) = (1+nu) p a^2 / (E (b^2-a^2)) ((1-2 nu) a + b^2/a), plane strain (measured -0.08 / -0.11 / -0.15 %)"

  - id: lame-ring.outer-radial
    requirement: on the quarter ring the mean radial displacement of the outer surface shall be Lame's u_r(b) within 1 % on three distributions
    label: quick
    case: lame-ring
    for_each: {particles.distribution: [mesh, hex, packed]}
    quantity: u_outer_radial
    expect: {near: 1.66157894736842e-5, rel_tol: 0.01}
    source: "case header: u_r(b) = (1+nu) p a^2 / (E (b^2-a^2)) ((1-2 nu) b + b), plane strain (measured -0.07 / -0.11 / -0.14 %)"

  - id: lame-ring.inner-radial.fem
    requirement: the FEM on the same quarter ring shall give the same u_r(a) as the particle solver within 1e-8 (the exact calibration is the CST)
    label: quick
    case: lame-ring
    solver: psm_fem
    quantity: u_inner_radial
    expect:
      near: reference
      rel_tol: 1.0e-8
      reference: {case: lame-ring, solver: psm}
    source: "docs/spring-model.md: the exact calibration equals t A B^T D B on every triangle; both solvers load through build_load_vector"

  - id: cantilever.tip-deflection
    requirement: the clamped cantilever with a tip force shall deflect as Timoshenko's beam (bending + shear, kappa = 5/6) within 1 % on two distributions
    label: quick
    case: cantilever-tip-load
    for_each: {particles.distribution: [hex, mesh]}
    quantity: tip_deflection
    expect: {near: -1.0604e-3, rel_tol: 0.01}
    source: "case header: delta = P L^3/(3 E I) + P L/(kappa G A) = 1.06040e-3 m; the clamp and the CST's locking are a fraction of the 0.74 % shear part (measured -0.47 % at h = 2.4 mm, -0.20 % at 1.2 mm)"

  - id: cantilever.tip-deflection.fem
    requirement: the FEM on the same cantilever shall give the same tip deflection as the particle solver within 1e-8
    label: quick
    case: cantilever-tip-load
    solver: psm_fem
    quantity: tip_deflection
    expect:
      near: reference
      rel_tol: 1.0e-8
      reference: {case: cantilever-tip-load, solver: psm}
    source: "docs/spring-model.md: the exact calibration is the CST; the point force lands on the same particle in both (build_load_vector)"

  # ---- error norms against closed forms (issue 13, docs/verification.md) ----------------------
  # manufactured-square: a smooth field with its body force, tractions on two sides and its
  # displacements on the other two. The observed order between successive spacings (halvings)
  # of the L2 and energy norms of the error; measured values in each source.

  - id: norms.exact.hex.l2-rate
    requirement: on the manufactured square (hex distribution) the exact calibration's L2 error shall fall at order 2 (within 0.1) over four halvings of h
    label: quick
    case: manufactured-square
    set: {sweeps: "[]", model.calibration: exact, particles.distribution: hex}
    for_each: {particles.spacing: ["0.1", "0.05", "0.025", "0.0125"]}
    quantity: l2_error
    expect: {rate: [1.9, 2.1]}
    source: "the exact calibration is the CST (P1): O(h^2) in L2, O(h) in energy; measured relative errors 0.00378, 0.000959, 0.000241, 6.06e-05, orders 1.98, 1.99, 1.99"

  - id: norms.exact.hex.energy-rate
    requirement: on the manufactured square (hex distribution) the exact calibration's energy error shall fall at order 1 (within 0.1) over four halvings of h
    label: quick
    case: manufactured-square
    set: {sweeps: "[]", model.calibration: exact, particles.distribution: hex}
    for_each: {particles.spacing: ["0.1", "0.05", "0.025", "0.0125"]}
    quantity: energy_error
    expect: {rate: [0.9, 1.1]}
    source: "the exact calibration is the CST (P1): O(h^2) in L2, O(h) in energy; measured relative errors 0.0534, 0.0271, 0.0136, 0.0068, orders 0.98, 1.00, 1.00"

  - id: norms.exact.grid.l2-rate
    requirement: on the manufactured square (grid distribution) the exact calibration's L2 error shall fall at order 2 (within 0.1) over four halvings of h
    label: quick
    case: manufactured-square
    set: {sweeps: "[]", model.calibration: exact, particles.distribution: grid}
    for_each: {particles.spacing: ["0.1", "0.05", "0.025", "0.0125"]}
    quantity: l2_error
    expect: {rate: [1.9, 2.1]}
    source: "the exact calibration is the CST (P1): O(h^2) in L2, O(h) in energy; measured relative errors 0.00647, 0.00163, 0.000407, 0.000102, orders 1.99, 2.00, 2.00"

  - id: norms.exact.grid.energy-rate
    requirement: on the manufactured square (grid distribution) the exact calibration's energy error shall fall at order 1 (within 0.1) over four halvings of h
    label: quick
    case: manufactured-square
    set: {sweeps: "[]", model.calibration: exact, particles.distribution: grid}
    for_each: {particles.spacing: ["0.1", "0.05", "0.025", "0.0125"]}
    quantity: energy_error
    expect: {rate: [0.9, 1.1]}
    source: "the exact calibration is the CST (P1): O(h^2) in L2, O(h) in energy; measured relative errors 0.0683, 0.0342, 0.0171, 0.00854, orders 1.00, 1.00, 1.00"

  - id: norms.exact.mesh.l2-rate
    requirement: on the manufactured square (mesh distribution) the exact calibration's L2 error shall fall at order 2 (within 0.1) over four halvings of h
    label: quick
    case: manufactured-square
    set: {sweeps: "[]", model.calibration: exact, particles.distribution: mesh}
    for_each: {particles.spacing: ["0.1", "0.05", "0.025", "0.0125"]}
    quantity: l2_error
    expect: {rate: [1.9, 2.1]}
    source: "the exact calibration is the CST (P1): O(h^2) in L2, O(h) in energy; measured relative errors 0.00468, 0.00123, 0.000314, 7.67e-05, orders 1.93, 1.97, 2.03"

  - id: norms.exact.mesh.energy-rate
    requirement: on the manufactured square (mesh distribution) the exact calibration's energy error shall fall at order 1 (within 0.1) over four halvings of h
    label: quick
    case: manufactured-square
    set: {sweeps: "[]", model.calibration: exact, particles.distribution: mesh}
    for_each: {particles.spacing: ["0.1", "0.05", "0.025", "0.0125"]}
    quantity: energy_error
    expect: {rate: [0.9, 1.1]}
    source: "the exact calibration is the CST (P1): O(h^2) in L2, O(h) in energy; measured relative errors 0.056, 0.0289, 0.0145, 0.00716, orders 0.95, 0.99, 1.02"

  - id: norms.exact.jitter.l2-rate
    requirement: on the manufactured square (jitter distribution) the exact calibration's L2 error shall fall at order 2 (within 0.1) over four halvings of h
    label: quick
    case: manufactured-square
    set: {sweeps: "[]", model.calibration: exact, particles.distribution: jitter}
    for_each: {particles.spacing: ["0.1", "0.05", "0.025", "0.0125"]}
    quantity: l2_error
    expect: {rate: [1.9, 2.1]}
    source: "the exact calibration is the CST (P1): O(h^2) in L2, O(h) in energy; measured relative errors 0.0045, 0.00115, 0.000289, 7.37e-05, orders 1.97, 1.99, 1.97"

  - id: norms.exact.jitter.energy-rate
    requirement: on the manufactured square (jitter distribution) the exact calibration's energy error shall fall at order 1 (within 0.1) over four halvings of h
    label: quick
    case: manufactured-square
    set: {sweeps: "[]", model.calibration: exact, particles.distribution: jitter}
    for_each: {particles.spacing: ["0.1", "0.05", "0.025", "0.0125"]}
    quantity: energy_error
    expect: {rate: [0.9, 1.1]}
    source: "the exact calibration is the CST (P1): O(h^2) in L2, O(h) in energy; measured relative errors 0.0569, 0.0289, 0.0145, 0.00729, orders 0.98, 0.99, 1.00"

  - id: norms.exact.packed.l2-rate
    requirement: on the manufactured square (packed distribution) the exact calibration's L2 error shall fall at order 2 (within 0.1) over four halvings of h
    label: full
    case: manufactured-square
    set: {sweeps: "[]", model.calibration: exact, particles.distribution: packed}
    for_each: {particles.spacing: ["0.05", "0.025", "0.0125", "0.00625"]}
    quantity: l2_error
    expect: {rate: [1.9, 2.1]}
    source: "the exact calibration is the CST (P1): O(h^2) in L2, O(h) in energy; measured relative errors 0.00192, 0.00045, 0.000113, 2.85e-05, orders 2.09, 1.99, 1.99"

  - id: norms.exact.packed.energy-rate
    requirement: on the manufactured square (packed distribution) the exact calibration's energy error shall fall at order 1 (within 0.1) over four halvings of h
    label: full
    case: manufactured-square
    set: {sweeps: "[]", model.calibration: exact, particles.distribution: packed}
    for_each: {particles.spacing: ["0.05", "0.025", "0.0125", "0.00625"]}
    quantity: energy_error
    expect: {rate: [0.9, 1.1]}
    source: "the exact calibration is the CST (P1): O(h^2) in L2, O(h) in energy; measured relative errors 0.0356, 0.0176, 0.00884, 0.00441, orders 1.02, 1.00, 1.00"

  - id: norms.fem-p1.equals-exact
    requirement: the P1 FEM's energy error on the manufactured square shall equal the exact calibration's within 1e-8 at every spacing (one element, two codes)
    label: quick
    case: manufactured-square
    solver: psm_fem
    set: {sweeps: "[]", particles.distribution: hex}
    for_each: {particles.spacing: ["0.1", "0.05", "0.025", "0.0125"]}
    quantity: energy_error
    expect:
      near: reference
      rel_tol: 1.0e-8
      reference: {case: manufactured-square, solver: psm, set: {sweeps: "[]", model.calibration: exact, particles.distribution: hex}}
    source: "docs/spring-model.md: the exact calibration is t A B^T D B; both load through build_load_vector and measure through common/norms (measured equal to 10 digits)"

  - id: norms.fem-p2.l2-rate
    requirement: the P2 FEM (fem.degree 2, FE_SimplexP) on the manufactured square shall converge at order 3 (within 0.1) in the L2 norm over four halvings of h
    label: quick
    case: manufactured-square
    solver: psm_fem
    set: {sweeps: "[]", particles.distribution: hex, fem.degree: 2}
    for_each: {particles.spacing: ["0.1", "0.05", "0.025", "0.0125"]}
    quantity: l2_error
    expect: {rate: [2.9, 3.1]}
    source: "P2 on affine triangles with consistent loads: O(h^3) in L2, O(h^2) in energy; measured relative errors 4.4e-05, 5.79e-06, 7.29e-07, 9.15e-08, orders 2.92, 2.99, 2.99"

  - id: norms.fem-p2.energy-rate
    requirement: the P2 FEM (fem.degree 2, FE_SimplexP) on the manufactured square shall converge at order 2 (within 0.1) in the energy norm over four halvings of h
    label: quick
    case: manufactured-square
    solver: psm_fem
    set: {sweeps: "[]", particles.distribution: hex, fem.degree: 2}
    for_each: {particles.spacing: ["0.1", "0.05", "0.025", "0.0125"]}
    quantity: energy_error
    expect: {rate: [1.9, 2.1]}
    source: "P2 on affine triangles with consistent loads: O(h^3) in L2, O(h^2) in energy; measured relative errors 0.00135, 0.000349, 8.76e-05, 2.2e-05, orders 1.95, 1.99, 2.00"

  - id: norms.fem-p3.l2-rate
    requirement: the P3 FEM (fem.degree 3, the project's own Lagrange triangle) on the manufactured square shall converge at order 4 (within 0.1) in the L2 norm over four halvings of h
    label: quick
    case: manufactured-square
    solver: psm_fem
    set: {sweeps: "[]", particles.distribution: hex, fem.degree: 3}
    for_each: {particles.spacing: ["0.1", "0.05", "0.025", "0.0125"]}
    quantity: l2_error
    expect: {rate: [3.9, 4.1]}
    source: "P3 on affine triangles with consistent loads: O(h^4) in L2, O(h^3) in energy; measured relative errors 5.4e-07, 3.59e-08, 2.26e-09, 1.41e-10, orders 3.91, 3.99, 4.00"

  - id: norms.fem-p3.energy-rate
    requirement: the P3 FEM (fem.degree 3, the project's own Lagrange triangle) on the manufactured square shall converge at order 3 (within 0.1) in the energy norm over four halvings of h
    label: quick
    case: manufactured-square
    solver: psm_fem
    set: {sweeps: "[]", particles.distribution: hex, fem.degree: 3}
    for_each: {particles.spacing: ["0.1", "0.05", "0.025", "0.0125"]}
    quantity: energy_error
    expect: {rate: [2.9, 3.1]}
    source: "P3 on affine triangles with consistent loads: O(h^4) in L2, O(h^3) in energy; measured relative errors 2.31e-05, 3.02e-06, 3.80e-07, 4.76e-08, orders 2.93, 2.99, 3.00"

  - id: norms.fem-p3.cantilever-exact
    requirement: the P3 FEM shall reproduce the cantilever's exact elasticity solution (Timoshenko and Goodier's, a cubic field) to round-off, a relative energy error of at most 1e-9 at h = 20 and 10 mm
    label: quick
    case: cantilever-end-shear
    solver: psm_fem
    set: {sweeps: "[]", fem.degree: 3}
    for_each: {particles.spacing: ["0.02", "0.01"]}
    quantity: energy_error_relative
    expect: {at_most: 1.0e-9}
    source: "case header: u is a cubic polynomial of x, y, which P3 contains; measured 1.20e-11, 1.52e-11 (P2: 2.86e-3, 7.22e-4)"

  - id: fem.high-order.cantilever.reaction
    requirement: at fem.degree 2 and 3 the cantilever's fixed end shall carry the end shear's resultant P = 10 kN (reaction_fixed-end_y, the particles' and the edge nodes' K u - f) within 1e-9
    label: quick
    case: cantilever-end-shear
    solver: psm_fem
    set: {sweeps: "[]", particles.spacing: "0.02"}
    for_each: {fem.degree: ["2", "3"]}
    quantity: reaction_fixed-end_y
    expect: {near: 10000, rel_tol: 1.0e-9}
    source: "equilibrium of the beam (case header: the traction's resultant P downward); measured 9999.99999995 (P2), 10000.0000002 (P3)"

  - id: norms.explicit-equals-static
    requirement: the damped explicit solver's L2 error on the manufactured square shall be the static solve's within 1e-4 (relative) at two spacings
    label: quick
    case: manufactured-square
    set: {sweeps: "[]", model.calibration: exact, particles.distribution: hex, solver.method: explicit}
    for_each: {particles.spacing: ["0.1", "0.05"]}
    quantity: l2_error
    expect:
      near: reference
      rel_tol: 1.0e-4
      reference: {case: manufactured-square, solver: psm, set: {sweeps: "[]", model.calibration: exact, particles.distribution: hex}}
    source: "the explicit run stops at an unbalanced-force ratio of 1e-9 (explicit_vs_static <= 5.3e-8); measured relative L2 errors 3.7798e-3 and 9.5868e-4 for both. Not the energy error: by Galerkin orthogonality it moves with the square of the difference (measured equal to 1e-16)"

  # The approximate calibrations and the DEM comparator: the energy error of the manufactured
  # square from h = 25 to 12.5 to 6.25 to 3.125 mm, where the exact calibration halves it at each
  # step. A floor (observed order near 0) is declared as its band over the four spacings; a slow
  # convergence as its observed order.

  - id: norms.paper.hex.energy-rate
    requirement: on the manufactured square (hex) the paper calibration's energy error shall fall at an observed order in [0.49, 0.87] from h = 25 to 3.125 mm, where the exact calibration gives order 1
    label: full
    case: manufactured-square
    set: {sweeps: "[]", model.calibration: paper, particles.distribution: hex}
    for_each: {particles.spacing: ["0.025", "0.0125", "0.00625", "0.003125"]}
    quantity: energy_error
    expect: {rate: [0.49, 0.87]}
    source: "measured relative energy errors 0.01868, 0.01133, 0.007253, 0.004826 at h = 25, 12.5, 6.25, 3.125 mm (orders 0.72, 0.64, 0.59)"

  - id: norms.paper.grid.energy-rate
    requirement: on the manufactured square (grid) the paper calibration's energy error shall fall at an observed order in [0.03, 0.46] from h = 25 to 3.125 mm (a floor approached), where the exact calibration gives order 1
    label: full
    case: manufactured-square
    set: {sweeps: "[]", model.calibration: paper, particles.distribution: grid}
    for_each: {particles.spacing: ["0.025", "0.0125", "0.00625", "0.003125"]}
    quantity: energy_error
    expect: {rate: [0.03, 0.46]}
    source: "measured relative energy errors 0.0496, 0.04012, 0.03531, 0.03287 at h = 25, 12.5, 6.25, 3.125 mm (orders 0.31, 0.18, 0.10)"

  - id: norms.paper.mesh.energy-floor
    requirement: on the manufactured square (mesh) the paper calibration's relative energy error shall stay on a floor between 0.108 and 0.14 from h = 25 to 3.125 mm, where the exact calibration's error halves
    label: full
    case: manufactured-square
    set: {sweeps: "[]", model.calibration: paper, particles.distribution: mesh}
    for_each: {particles.spacing: ["0.025", "0.0125", "0.00625", "0.003125"]}
    quantity: energy_error_relative
    expect: {between: [0.108, 0.14]}
    source: "measured 0.1204, 0.125, 0.1264, 0.1269 at h = 25, 12.5, 6.25, 3.125 mm (orders -0.05, -0.02, -0.01); bounds 0.9 x the smallest, 1.1 x the largest; the exact calibration 0.0136, 0.0068, 0.0034 at the first three (hex), order 1"

  - id: norms.paper.packed.energy-floor
    requirement: on the manufactured square (packed) the paper calibration's relative energy error shall stay on a floor between 0.118 and 0.148 from h = 25 to 3.125 mm, where the exact calibration's error halves
    label: full
    case: manufactured-square
    set: {sweeps: "[]", model.calibration: paper, particles.distribution: packed}
    for_each: {particles.spacing: ["0.025", "0.0125", "0.00625", "0.003125"]}
    quantity: energy_error_relative
    expect: {between: [0.118, 0.148]}
    source: "measured 0.1349, 0.1312, 0.132, 0.1311 at h = 25, 12.5, 6.25, 3.125 mm (orders 0.04, -0.01, 0.01); bounds 0.9 x the smallest, 1.1 x the largest; the exact calibration 0.0136, 0.0068, 0.0034 at the first three (hex), order 1"

  - id: norms.paper.jitter.energy-floor
    requirement: on the manufactured square (jitter) the paper calibration's relative energy error shall stay on a floor between 0.0817 and 0.101 from h = 25 to 3.125 mm, where the exact calibration's error halves
    label: full
    case: manufactured-square
    set: {sweeps: "[]", model.calibration: paper, particles.distribution: jitter}
    for_each: {particles.spacing: ["0.025", "0.0125", "0.00625", "0.003125"]}
    quantity: energy_error_relative
    expect: {between: [0.0817, 0.101]}
    source: "measured 0.09219, 0.09153, 0.09094, 0.09077 at h = 25, 12.5, 6.25, 3.125 mm (orders 0.01, 0.01, 0.00); bounds 0.9 x the smallest, 1.1 x the largest; the exact calibration 0.0136, 0.0068, 0.0034 at the first three (hex), order 1"

  - id: norms.paper-fit8.hex.energy-rate
    requirement: on the manufactured square (hex) the paper-fit8 calibration's energy error shall fall at an observed order in [0.83, 1.14] from h = 25 to 3.125 mm, where the exact calibration gives order 1
    label: full
    case: manufactured-square
    set: {sweeps: "[]", model.calibration: paper-fit8, particles.distribution: hex}
    for_each: {particles.spacing: ["0.025", "0.0125", "0.00625", "0.003125"]}
    quantity: energy_error
    expect: {rate: [0.83, 1.14]}
    source: "measured relative energy errors 0.01364, 0.00685, 0.003472, 0.001747 at h = 25, 12.5, 6.25, 3.125 mm (orders 0.99, 0.98, 0.99)"

  - id: norms.paper-fit8.grid.energy-rate
    requirement: on the manufactured square (grid) the paper-fit8 calibration's energy error shall fall at order 1 (within 0.1) over four halvings of h, as the exact calibration's
    label: quick
    case: manufactured-square
    set: {sweeps: "[]", model.calibration: paper-fit8, particles.distribution: grid}
    for_each: {particles.spacing: ["0.1", "0.05", "0.025", "0.0125"]}
    quantity: energy_error
    expect: {rate: [0.9, 1.1]}
    source: "the grid's triangles are isosceles right triangles, where the fit is the CST (docs/verification.md); measured energy errors 2.28688, 1.14434, 0.572159, 0.286048 (relative 0.0683 ... 0.00854), orders 0.999, 1.000, 1.000"

  - id: norms.paper-fit8.grid.equals-exact
    requirement: on the manufactured square (grid) the paper-fit8 calibration's energy error shall be the exact calibration's within 1e-8 at every spacing
    label: quick
    case: manufactured-square
    set: {sweeps: "[]", model.calibration: paper-fit8, particles.distribution: grid}
    for_each: {particles.spacing: ["0.1", "0.05", "0.025", "0.0125"]}
    quantity: energy_error
    expect:
      near: reference
      rel_tol: 1.0e-8
      reference: {case: manufactured-square, solver: psm, set: {sweeps: "[]", model.calibration: exact, particles.distribution: grid}}
    source: "paper-fit8 fits the paper's eight coefficients to the CST; on isosceles triangles the fit is exact (docs/spring-model.md); measured equal to 1e-14 relative at all four spacings"

  - id: norms.paper-fit8.mesh.energy-floor
    requirement: on the manufactured square (mesh) the paper-fit8 calibration's relative energy error shall stay on a floor between 0.0169 and 0.0259 from h = 25 to 3.125 mm, where the exact calibration's error halves
    label: full
    case: manufactured-square
    set: {sweeps: "[]", model.calibration: paper-fit8, particles.distribution: mesh}
    for_each: {particles.spacing: ["0.025", "0.0125", "0.00625", "0.003125"]}
    quantity: energy_error_relative
    expect: {between: [0.0169, 0.0259]}
    source: "measured 0.02358, 0.02002, 0.01932, 0.01878 at h = 25, 12.5, 6.25, 3.125 mm (orders 0.24, 0.05, 0.04); bounds 0.9 x the smallest, 1.1 x the largest; the exact calibration 0.0136, 0.0068, 0.0034 at the first three (hex), order 1"

  - id: norms.paper-fit8.packed.energy-floor
    requirement: on the manufactured square (packed) the paper-fit8 calibration's relative energy error shall stay on a floor between 0.0239 and 0.0341 from h = 25 to 3.125 mm, where the exact calibration's error halves
    label: full
    case: manufactured-square
    set: {sweeps: "[]", model.calibration: paper-fit8, particles.distribution: packed}
    for_each: {particles.spacing: ["0.025", "0.0125", "0.00625", "0.003125"]}
    quantity: energy_error_relative
    expect: {between: [0.0239, 0.0341]}
    source: "measured 0.03104, 0.02813, 0.02726, 0.02653 at h = 25, 12.5, 6.25, 3.125 mm (orders 0.14, 0.05, 0.04); bounds 0.9 x the smallest, 1.1 x the largest; the exact calibration 0.0136, 0.0068, 0.0034 at the first three (hex), order 1"

  - id: norms.paper-fit8.jitter.energy-floor
    requirement: on the manufactured square (jitter) the paper-fit8 calibration's relative energy error shall stay on a floor between 0.0169 and 0.0265 from h = 25 to 3.125 mm, where the exact calibration's error halves
    label: full
    case: manufactured-square
    set: {sweeps: "[]", model.calibration: paper-fit8, particles.distribution: jitter}
    for_each: {particles.spacing: ["0.025", "0.0125", "0.00625", "0.003125"]}
    quantity: energy_error_relative
    expect: {between: [0.0169, 0.0265]}
    source: "measured 0.02412, 0.02074, 0.01912, 0.01874 at h = 25, 12.5, 6.25, 3.125 mm (orders 0.22, 0.12, 0.03); bounds 0.9 x the smallest, 1.1 x the largest; the exact calibration 0.0136, 0.0068, 0.0034 at the first three (hex), order 1"

  - id: norms.dem.hex.energy-rate
    requirement: on the manufactured square (hex) the dem calibration's energy error shall fall at an observed order in [0.03, 0.43] from h = 25 to 3.125 mm (a floor approached), where the exact calibration gives order 1
    label: full
    case: manufactured-square
    set: {sweeps: "[]", model.calibration: dem, particles.distribution: hex}
    for_each: {particles.spacing: ["0.025", "0.0125", "0.00625", "0.003125"]}
    quantity: energy_error
    expect: {rate: [0.03, 0.43]}
    source: "measured relative energy errors 0.07489, 0.06175, 0.05434, 0.05036 at h = 25, 12.5, 6.25, 3.125 mm (orders 0.28, 0.18, 0.11)"

  - id: norms.dem.grid.energy-floor
    requirement: on the manufactured square (grid) the dem calibration's relative energy error shall stay on a floor between 0.167 and 0.223 from h = 25 to 3.125 mm, where the exact calibration's error halves
    label: full
    case: manufactured-square
    set: {sweeps: "[]", model.calibration: dem, particles.distribution: grid}
    for_each: {particles.spacing: ["0.025", "0.0125", "0.00625", "0.003125"]}
    quantity: energy_error_relative
    expect: {between: [0.167, 0.223]}
    source: "measured 0.2025, 0.1932, 0.1884, 0.186 at h = 25, 12.5, 6.25, 3.125 mm (orders 0.07, 0.04, 0.02); bounds 0.9 x the smallest, 1.1 x the largest; the exact calibration 0.0136, 0.0068, 0.0034 at the first three (hex), order 1"

  - id: norms.dem.mesh.energy-floor
    requirement: on the manufactured square (mesh) the dem calibration's relative energy error shall stay on a floor between 0.223 and 0.283 from h = 25 to 3.125 mm, where the exact calibration's error halves
    label: full
    case: manufactured-square
    set: {sweeps: "[]", model.calibration: dem, particles.distribution: mesh}
    for_each: {particles.spacing: ["0.025", "0.0125", "0.00625", "0.003125"]}
    quantity: energy_error_relative
    expect: {between: [0.223, 0.283]}
    source: "measured 0.248, 0.2575, 0.2569, 0.2575 at h = 25, 12.5, 6.25, 3.125 mm (orders -0.05, 0.00, -0.00); bounds 0.9 x the smallest, 1.1 x the largest; the exact calibration 0.0136, 0.0068, 0.0034 at the first three (hex), order 1"

  - id: norms.dem.packed.energy-floor
    requirement: on the manufactured square (packed) the dem calibration's relative energy error shall stay on a floor between 0.255 and 0.324 from h = 25 to 3.125 mm, where the exact calibration's error halves
    label: full
    case: manufactured-square
    set: {sweeps: "[]", model.calibration: dem, particles.distribution: packed}
    for_each: {particles.spacing: ["0.025", "0.0125", "0.00625", "0.003125"]}
    quantity: energy_error_relative
    expect: {between: [0.255, 0.324]}
    source: "measured 0.2942, 0.2847, 0.2853, 0.2831 at h = 25, 12.5, 6.25, 3.125 mm (orders 0.05, -0.00, 0.01); bounds 0.9 x the smallest, 1.1 x the largest; the exact calibration 0.0136, 0.0068, 0.0034 at the first three (hex), order 1"

  - id: norms.dem.jitter.energy-floor
    requirement: on the manufactured square (jitter) the dem calibration's relative energy error shall stay on a floor between 0.197 and 0.248 from h = 25 to 3.125 mm, where the exact calibration's error halves
    label: full
    case: manufactured-square
    set: {sweeps: "[]", model.calibration: dem, particles.distribution: jitter}
    for_each: {particles.spacing: ["0.025", "0.0125", "0.00625", "0.003125"]}
    quantity: energy_error_relative
    expect: {between: [0.197, 0.248]}
    source: "measured 0.2254, 0.222, 0.219, 0.2184 at h = 25, 12.5, 6.25, 3.125 mm (orders 0.02, 0.02, 0.00); bounds 0.9 x the smallest, 1.1 x the largest; the exact calibration 0.0136, 0.0068, 0.0034 at the first three (hex), order 1"

  # manufactured-disc: a curved boundary (the mesh's chords) with the field's displacements on
  # it and its body force inside: the same orders as on the square.

  - id: norms.disc.exact.hex.l2-rate
    requirement: on the manufactured disc (hex distribution) the exact calibration's L2 error shall fall at order 2 (within 0.1) over four halvings of h
    label: quick
    case: manufactured-disc
    set: {sweeps: "[]", model.calibration: exact, particles.distribution: hex}
    for_each: {particles.spacing: ["0.02", "0.01", "0.005", "0.0025"]}
    quantity: l2_error
    expect: {rate: [1.9, 2.1]}
    source: "the exact calibration is the CST; the field is smooth beyond the circle, so the chord polygon's problem has it as its solution; measured relative errors 0.0364, 0.00929, 0.00232, 0.000559, orders 1.97, 2.00, 2.06"

  - id: norms.disc.exact.hex.energy-rate
    requirement: on the manufactured disc (hex distribution) the exact calibration's energy error shall fall at order 1 (within 0.1) over four halvings of h
    label: quick
    case: manufactured-disc
    set: {sweeps: "[]", model.calibration: exact, particles.distribution: hex}
    for_each: {particles.spacing: ["0.02", "0.01", "0.005", "0.0025"]}
    quantity: energy_error
    expect: {rate: [0.9, 1.1]}
    source: "the exact calibration is the CST; the field is smooth beyond the circle, so the chord polygon's problem has it as its solution; measured relative errors 0.193, 0.0979, 0.0486, 0.0243, orders 0.98, 1.01, 1.00"

  - id: norms.disc.exact.mesh.l2-rate
    requirement: on the manufactured disc (mesh distribution) the exact calibration's L2 error shall fall at order 2 (within 0.1) over four halvings of h
    label: quick
    case: manufactured-disc
    set: {sweeps: "[]", model.calibration: exact, particles.distribution: mesh}
    for_each: {particles.spacing: ["0.02", "0.01", "0.005", "0.0025"]}
    quantity: l2_error
    expect: {rate: [1.9, 2.1]}
    source: "the exact calibration is the CST; the field is smooth beyond the circle, so the chord polygon's problem has it as its solution; measured relative errors 0.0275, 0.00735, 0.00188, 0.000475, orders 1.90, 1.97, 1.98"

  - id: norms.disc.exact.mesh.energy-rate
    requirement: on the manufactured disc (mesh distribution) the exact calibration's energy error shall fall at order 1 (within 0.1) over four halvings of h
    label: quick
    case: manufactured-disc
    set: {sweeps: "[]", model.calibration: exact, particles.distribution: mesh}
    for_each: {particles.spacing: ["0.02", "0.01", "0.005", "0.0025"]}
    quantity: energy_error
    expect: {rate: [0.9, 1.1]}
    source: "the exact calibration is the CST; the field is smooth beyond the circle, so the chord polygon's problem has it as its solution; measured relative errors 0.187, 0.0961, 0.0489, 0.0245, orders 0.96, 0.97, 1.00"

  - id: norms.disc.exact.grid.l2-rate
    requirement: on the manufactured disc (grid distribution) the exact calibration's L2 error shall fall at order 2 (within 0.1) over four halvings of h
    label: quick
    case: manufactured-disc
    set: {sweeps: "[]", model.calibration: exact, particles.distribution: grid}
    for_each: {particles.spacing: ["0.02", "0.01", "0.005", "0.0025"]}
    quantity: l2_error
    expect: {rate: [1.9, 2.1]}
    source: "the exact calibration is the CST; the field is smooth beyond the circle, so the chord polygon's problem has it as its solution; measured relative errors 0.0409, 0.0105, 0.0027, 0.00068, orders 1.96, 1.96, 1.99"

  - id: norms.disc.exact.grid.energy-rate
    requirement: on the manufactured disc (grid distribution) the exact calibration's energy error shall fall at order 1 (within 0.1) over four halvings of h
    label: quick
    case: manufactured-disc
    set: {sweeps: "[]", model.calibration: exact, particles.distribution: grid}
    for_each: {particles.spacing: ["0.02", "0.01", "0.005", "0.0025"]}
    quantity: energy_error
    expect: {rate: [0.9, 1.1]}
    source: "the exact calibration is the CST; the field is smooth beyond the circle, so the chord polygon's problem has it as its solution; measured relative errors 0.205, 0.105, 0.053, 0.0265, orders 0.97, 0.98, 1.00"

  - id: norms.disc.exact.packed.l2-rate
    requirement: on the manufactured disc (packed distribution) the exact calibration's L2 error shall fall at order 2 (within 0.1) over four halvings of h
    label: quick
    case: manufactured-disc
    set: {sweeps: "[]", model.calibration: exact, particles.distribution: packed}
    for_each: {particles.spacing: ["0.01", "0.005", "0.0025", "0.00125"]}
    quantity: l2_error
    expect: {rate: [1.9, 2.1]}
    source: "the exact calibration is the CST; the field is smooth beyond the circle, so the chord polygon's problem has it as its solution; from h = 10 mm (the packing at 20 mm has 88 particles: order 1.90 on its first step); measured relative errors 0.0133, 0.00325, 0.000816, 0.000205, orders 2.04, 1.99, 2.00"

  - id: norms.disc.exact.packed.energy-rate
    requirement: on the manufactured disc (packed distribution) the exact calibration's energy error shall fall at order 1 (within 0.1) over four halvings of h
    label: quick
    case: manufactured-disc
    set: {sweeps: "[]", model.calibration: exact, particles.distribution: packed}
    for_each: {particles.spacing: ["0.01", "0.005", "0.0025", "0.00125"]}
    quantity: energy_error
    expect: {rate: [0.9, 1.1]}
    source: "the exact calibration is the CST; the field is smooth beyond the circle, so the chord polygon's problem has it as its solution; from h = 10 mm as the L2 check; measured relative errors 0.124, 0.0609, 0.0305, 0.0152, orders 1.02, 1.00, 1.00"

  - id: norms.disc.exact.jitter.l2-rate
    requirement: on the manufactured disc (jitter distribution) the exact calibration's L2 error shall fall at order 2 (within 0.1) over four halvings of h
    label: quick
    case: manufactured-disc
    set: {sweeps: "[]", model.calibration: exact, particles.distribution: jitter}
    for_each: {particles.spacing: ["0.02", "0.01", "0.005", "0.0025"]}
    quantity: l2_error
    expect: {rate: [1.9, 2.1]}
    source: "the exact calibration is the CST; the field is smooth beyond the circle, so the chord polygon's problem has it as its solution; measured relative errors 0.0408, 0.0105, 0.00265, 0.000644, orders 1.96, 1.98, 2.04"

  - id: norms.disc.exact.jitter.energy-rate
    requirement: on the manufactured disc (jitter distribution) the exact calibration's energy error shall fall at order 1 (within 0.1) over four halvings of h
    label: quick
    case: manufactured-disc
    set: {sweeps: "[]", model.calibration: exact, particles.distribution: jitter}
    for_each: {particles.spacing: ["0.02", "0.01", "0.005", "0.0025"]}
    quantity: energy_error
    expect: {rate: [0.9, 1.1]}
    source: "the exact calibration is the CST; the field is smooth beyond the circle, so the chord polygon's problem has it as its solution; measured relative errors 0.206, 0.104, 0.0519, 0.026, orders 0.99, 1.00, 1.00"

  # LAMMPS through its adapter (adapters/lammps, docs/solver-contract.md): the same network and
  # springs as psm's dem-normal calibration; CTest label lammps (verification/solvers.yaml),
  # skipped where lmp is not installed.
  - id: lammps.five-distributions.E2
    requirement: LAMMPS (harmonic bonds, energy minimisation) shall give psm's dem-normal E2 within 1e-4 (relative) on every distribution
    label: quick
    case: five-distributions
    solver: lammps
    set: {model.calibration: dem-normal}
    for_each: {particles.distribution: [hex, grid, mesh, packed, jitter]}
    quantity: E2
    expect:
      near: reference
      rel_tol: 1.0e-4
      reference: {case: five-distributions, solver: psm, set: {model.calibration: dem-normal}}
    source: "docs/solver-contract.md: the same springs; LAMMPS is geometrically nonlinear (r - r0 against psm's (u_b - u_a).e), a difference proportional to the strain |v_t|/H = 2.5e-5; measured 3.4e-6 to 1.9e-5, 10x at 10x the load; the minimiser (ftol 1e-6 of the load) adds ~5e-7"

  - id: lammps.five-distributions.nu2
    requirement: LAMMPS shall give psm's dem-normal nu2 within 1e-4 (relative) on every distribution
    label: quick
    case: five-distributions
    solver: lammps
    set: {model.calibration: dem-normal}
    for_each: {particles.distribution: [hex, grid, mesh, packed, jitter]}
    quantity: nu2
    expect:
      near: reference
      rel_tol: 1.0e-4
      reference: {case: five-distributions, solver: psm, set: {model.calibration: dem-normal}}
    source: "as for E2: measured 2.0e-6 to 1.7e-5, proportional to the load"

  - id: lammps.five-distributions.network-error
    requirement: the central-force network LAMMPS holds shall miss the exact E2 by 2 to 30 % on every distribution (the error of a normal-spring network that the exact calibration does not make)
    label: quick
    case: five-distributions
    solver: lammps
    set: {model.calibration: dem-normal}
    for_each: {particles.distribution: [hex, grid, mesh, packed, jitter]}
    quantity: E2_error
    expect: {between: [0.02, 0.30]}
    source: "docs/solver-contract.md: a regular central-force lattice has nu = 1/3 and E = 2 E2 / (3 (1 - nu2)) = 38.1 GPa against 40.12; measured 2.6 % (hex) to 25.2 % (grid)"
