# The verification harness (issue 5) builds here on top of both solvers. For now: the
# command-line checks of the main job (the psm program's own acceptance output).
