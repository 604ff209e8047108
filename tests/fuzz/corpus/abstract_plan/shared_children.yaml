# Both targets need O3 and O4 gone; O4 needs O5. Removed once each.
# Expected: <remove O3, remove O5>, <remove O4, ->, <grasp O1, grasp O2>.
name: shared_children
targets: [O1, O2]
paths:
  O1: {R1: [O3, O4], R2: null}
  O2: {R1: null, R2: [O3, O4]}
  O3: {R1: [], R2: []}
  O4: {R1: [O5], R2: [O5]}
  O5: {R1: [], R2: []}
