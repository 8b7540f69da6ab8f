# LAMMPS in Table 1 and in speed against error (docs/solver-contract.md): the study of
# reports/lammps_section.sh, a file of its own so that the other sections' `study --label report`
# never need lmp (psm_verify study reports/studies_lammps.yaml --out DIR).
studies:
  - id: table1-lammps
    title: >-
      five-distributions (paper 3.2, Table 1) on the conventional DEM networks: psm's dem (normal
      and tangential springs), psm's dem-normal (normal springs only) and LAMMPS holding the
      dem-normal network as harmonic bonds (adapters/lammps), beside the exact calibration
    runs:
      - case: five-distributions
        line: psm exact
        for_each:
          particles.distribution: [hex, grid, mesh, packed, jitter]
          particles.spacing: ["0.005", "0.0025"]
          model.calibration: [exact]
      - case: five-distributions
        line: psm dem
        for_each:
          particles.distribution: [hex, grid, mesh, packed, jitter]
          particles.spacing: ["0.005", "0.0025"]
          model.calibration: [dem]
      - case: five-distributions
        line: psm dem-normal
        for_each:
          particles.distribution: [hex, grid, mesh, packed, jitter]
          particles.spacing: ["0.005", "0.0025"]
          model.calibration: [dem-normal]
      - case: five-distributions
        solver: lammps
        line: LAMMPS
        set: {model.calibration: dem-normal}
        for_each:
          particles.distribution: [hex, grid, mesh, packed, jitter]
          particles.spacing: ["0.005", "0.0025"]
    columns: [E2, nu2, E2_error, nu2_error, n_particles, lammps_iterations, solve_seconds,
              wall_seconds]
    derived:
      - {name: E2_vs_psm, of: E2, relative_to: psm dem-normal, match: [particles.distribution, particles.spacing]}
      - {name: nu2_vs_psm, of: nu2, relative_to: psm dem-normal, match: [particles.distribution, particles.spacing]}
    table:
      rows: [particles.distribution, particles.spacing]
      columns: line
      format: "%.2e"
      cells:
        - {quantity: E2_error, title: "E₂ err"}
        - {quantity: nu2_error, title: "ν₂ err"}
        - {quantity: E2_vs_psm, title: "− psm E₂", format: "%+.1e", line: LAMMPS}
        - {quantity: nu2_vs_psm, title: "− psm ν₂", format: "%+.1e", line: LAMMPS}
    timeout: 600
