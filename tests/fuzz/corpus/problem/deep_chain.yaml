# A chain: O1 <- O2 <- O3 <- O4 <- O5. Expected: 5 steps, removing O5, O4, O3, O2, then
# R1 grasps O1.
name: deep_chain
targets: [O1]
paths:
  O1: {R1: [O2], R2: null}
  O2: {R1: [O3], R2: [O3]}
  O3: {R1: [O4], R2: [O4]}
  O4: {R1: [O5], R2: [O5]}
  O5: {R1: [], R2: []}
