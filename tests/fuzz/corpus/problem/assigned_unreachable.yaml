# O1 is assigned to R2, which cannot reach it (R1 could). Expected: no solution, proven.
name: assigned_unreachable
targets: [O1]
assign: {O1: R2}
paths:
  O1: {R1: [], R2: null}
