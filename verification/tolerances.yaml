# Tolerance per quantity for `psm_verify baseline compare`: the first rule whose `match` text is
# part of the quantity's name applies; `default` otherwise. Elastic quantities are tight, errors
# that are round-off are compared absolutely, peaks and step counts more loosely.
default: {rel: 1.0e-9, abs: 1.0e-15}
rules:
  # Explicit failure runs (the runs that report explicit_steps and broken_springs; a rule with
  # runs_with applies to those runs only, docs/harness.md): after the first break, which of two
  # nearly equally loaded edges breaks next is decided by round-off, and the crack that follows
  # differs. Measured (2026-12-23, the five committed runs): numbering the particles along their
  # own Hilbert curve instead of by first use (the same triangles, edges and per-particle force
  # sums; only the order of the global sums, and so the stops of the loading, differ) moved the
  # first break by up to 6.9e-4, the stiffness 1.1e-3, the energy ratio 7e-5, the peaks 2.4 %,
  # the steps and loading time 15 %, the post-peak counts up to 18 % (broken shear 4 -> 9), the
  # boundary work 11 %, the curve 24 % (relative L2), the final ratios 15 % and 0.043 absolute,
  # the final reactions by up to 1.6 x and in sign (-259 -> +2076 N): those are not compared in
  # these runs (listed as such). The tolerances are about twice the rest: these runs catch gross
  # changes of the explicit path; the event-driven runs (moved by 1e-13) guard the method.
  - {match: first_break, rel: 2.0e-3, runs_with: [explicit_steps, broken_springs]}
  - {match: stiffness, rel: 3.0e-3, runs_with: [explicit_steps, broken_springs]}
  - {match: max_energy_ratio, rel: 2.0e-4, runs_with: [explicit_steps, broken_springs]}
  - {match: peak, rel: 5.0e-2, runs_with: [explicit_steps, broken_springs]}
  - {match: explicit_steps, rel: 0.3, runs_with: [explicit_steps, broken_springs]}
  - {match: loading_time, rel: 0.3, runs_with: [explicit_steps, broken_springs]}
  - {match: broken, rel: 0.3, abs: 10, runs_with: [explicit_steps, broken_springs]}
  - {match: damaged_triangles, rel: 0.4, runs_with: [explicit_steps, broken_springs]}
  - {match: curve_points, rel: 0.3, runs_with: [explicit_steps, broken_springs]}
  - {match: free_particles, abs: 5, runs_with: [explicit_steps, broken_springs]}
  - {match: boundary_work, rel: 0.25, runs_with: [explicit_steps, broken_springs]}
  - {match: final_displacement_ratio, rel: 0.3, runs_with: [explicit_steps, broken_springs]}
  - {match: final_force_ratio, abs: 0.1, runs_with: [explicit_steps, broken_springs]}
  - {match: reaction_, compare: false, runs_with: [explicit_steps, broken_springs]}
  - {match: curve (relative L2), rel: 0.5, runs_with: [explicit_steps, broken_springs]}
  # The critical time step is a Lanczos estimate stopped at a residual of 1e-8 of lambda_max; its
  # start vector is laid on the dofs by index, so another numbering moves it (measured: up to
  # 1.8e-8 relative).
  - {match: time_step, rel: 5.0e-8}
  - {match: _error, abs: 1.0e-8}            # round-off-sized errors (explicit: ~tolerance): absolute
  - {match: E2, rel: 1.0e-8}                # explicit runs reach equilibrium to 1e-9 only
  - {match: nu2, rel: 1.0e-8}
  - {match: diff_rel, abs: 1.0e-9}
  - {match: explicit_vs_static, abs: 1.0e-6}
  # Steps to equilibrium under local (Cundall) damping depend on round-off: its sign(v) term
  # makes the path to equilibrium chaotic. Summing the same forces in another order (the gather
  # schedule against the colour schedule) moved them by up to 9.9 % (mesh), 4.4 % (jitter); the
  # global sums in another order (particles by first use against along their own curve) by up
  # to 23.7 % (jitter, 26200 -> 32400 steps).
  - {match: explicit_steps, rel: 0.5}
  # Iteration counts of an iterative solver are decided by round-off near its stopping
  # tolerance: CG + AMG took 41 iterations on the contrast-1000 block with the reference BLAS and
  # 42 with OpenBLAS (the AMG setup calls BLAS). A change of more than 5 % (and 2) is a change of
  # the method or the preconditioner.
  - {match: iterations, rel: 0.05, abs: 2}
  # Reactions (docs/results.md): those of an elastic run are the loads plus round-off (an
  # unloaded corner: 1e-11 ... 4e-4 N, the explicit solver's equilibrium tolerance); those at
  # the end of a failure run follow its breaks, compared as loosely as the broken counts.
  - {match: reaction_, rel: 2.0e-2, abs: 1.0}
  - {match: peak, rel: 1.0e-3}
  - {match: stiffness, rel: 1.0e-6}
  - {match: broken, rel: 0.02}
ignore: [_seconds, per_second, threads, n_ranks, residual, seed]  # n_ranks: how it ran (--ranks)
curve_rel_l2: 1.0e-2
