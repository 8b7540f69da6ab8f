# The solvers the harness can run (docs/solver-contract.md: the contract every solver keeps).
# Each entry:
#   name         what checks, studies, baselines and --solver call it
#   command      the command line, one item per argument; placeholders {build} (the build
#                folder), {case} (the case file), {out} (the run folder), {threads} (threads of
#                one run: 1, runs go in parallel), {set} (one `--set key=value` pair per override,
#                an item of its own). Any other {name} is an input error (psm_verify exits 2).
#   requires     programs it needs besides its own executable: a path, or a name found on PATH.
#                One missing: the solver is not available and its checks are skipped (exit 77).
#   features     the case features it supports (elastic, failure, displacement-control,
#                inclusions, cst-comparison); a check whose case asks for another is reported
#                "not applicable" (exit 77: neither failed nor passed).
#   mpi          true: it runs on MPI ranks (`ranks:` of a check, psm_verify --ranks)
#   label        an extra CTest label for the checks that run it (ctest -L lammps)
solvers:
  - name: psm
    description: the particle-spring solver (solver/)
    command: ["{build}/solver/psm", run, "{case}", --out, "{out}", --threads, "{threads}", "{set}"]
    features: [elastic, failure, displacement-control, inclusions, cst-comparison]

  - name: psm_fem
    description: the deal.II FEM reference, P1 triangles on the same mesh (reference_fem/)
    command: ["{build}/reference_fem/psm_fem", run, "{case}", --out, "{out}", "{set}"]
    features: [elastic, failure, displacement-control, inclusions]
    mpi: true

  - name: lammps
    description: >-
      LAMMPS (Debian package lammps, /usr/bin/lmp) through the adapter adapters/lammps: the
      case's Delaunay edges as harmonic bonds with the normal springs of the dem calibration
      (the dem-normal calibration of psm), static equilibrium by energy minimisation
    command: ["{build}/adapters/lammps/psm_lammps", run, "{case}", --out, "{out}", --threads,
              "{threads}", "{set}"]
    requires: [lmp]
    features: [elastic, inclusions]
    label: lammps
