# Every way to O1 runs into a loop. Expected: no solution, "O1: only loops remain (...)".
name: only_loops
targets: [O1]
paths:
  O1: {R1: [O3], R2: [O4]}
  O3: {R1: [O1], R2: [O4]}
  O4: {R1: [O3], R2: [O1]}
