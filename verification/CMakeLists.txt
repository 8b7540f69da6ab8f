# The verification harness builds here, on top of both solvers, with its own issue (see README).
