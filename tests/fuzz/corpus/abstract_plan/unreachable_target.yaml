# O2 cannot be reached by any robot. Expected: no solution, "O2: unreachable by R1 and R2".
name: unreachable_target
targets: [O1, O2]
paths:
  O1: {R1: [O3], R2: []}
  O2: {R1: null, R2: null}
  O3: {R1: [], R2: []}
