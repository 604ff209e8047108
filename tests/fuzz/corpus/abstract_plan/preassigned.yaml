# O1 must be grasped by R2 (the cheaper R1 path is not allowed), so O2 goes to R1.
# Expected: <remove O5, remove O6>, <grasp O2, grasp O1>.
name: preassigned
targets: [O1, O2]
assign: {O1: R2}
paths:
  O1: {R1: [O4], R2: [O5]}
  O2: {R1: [O6], R2: [O4]}
  O4: {R1: [], R2: []}
  O5: {R1: [], R2: []}
  O6: {R1: [], R2: []}
