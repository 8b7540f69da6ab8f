# Tolerance per quantity for `psm_verify baseline compare`: the first rule whose `match` text is
# part of the quantity's name applies; `default` otherwise. Elastic quantities are tight, errors
# that are round-off are compared absolutely, peaks and step counts more loosely.
default: {rel: 1.0e-9, abs: 1.0e-15}
rules:
  - {match: _error, abs: 1.0e-8}            # round-off-sized errors (explicit: ~tolerance): absolute
  - {match: E2, rel: 1.0e-8}                # explicit runs reach equilibrium to 1e-9 only
  - {match: nu2, rel: 1.0e-8}
  - {match: diff_rel, abs: 1.0e-9}
  - {match: explicit_vs_static, abs: 1.0e-6}
  # Steps to equilibrium under local (Cundall) damping depend on round-off: its sign(v) term
  # makes the path to equilibrium chaotic. Summing the same forces in another order (the gather
  # schedule against the colour schedule) moved them by up to 9.9 % (mesh), 4.4 % (jitter).
  - {match: explicit_steps, rel: 0.2}
  # Iteration counts of an iterative solver are decided by round-off near its stopping
  # tolerance: CG + AMG took 41 iterations on the contrast-1000 block with the reference BLAS and
  # 42 with OpenBLAS (the AMG setup calls BLAS). A change of more than 5 % (and 2) is a change of
  # the method or the preconditioner.
  - {match: iterations, rel: 0.05, abs: 2}
  - {match: peak, rel: 1.0e-3}
  - {match: stiffness, rel: 1.0e-6}
  - {match: broken, rel: 0.02}
ignore: [_seconds, per_second, threads, n_ranks, residual, seed]  # n_ranks: how it ran (--ranks)
curve_rel_l2: 1.0e-2
