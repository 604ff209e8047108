# Fig. 1 of the paper (the R^2 example) on the planar dual arm: boxes 0.05 high centred on the
# TCP plane z = 0.03 (5 mm above the plane, so a carried box clears the 2.5 mm padding).
# Laid out by scripts/design_scene.py (search fig1_planar, seed 7); score 0.0 against the paper's narrative.
name: fig1_planar
robot: planar_dual
seed: 2  # with seed 1 the roadmap gives R1 a way to O1 only past O4 and O6 (docs/experiments.md)
objects:
  - {id: O1, shape: box, size: [0.05, 0.05, 0.05], xyz: [0.616, -0.093, 0.03]}
  - {id: O2, shape: box, size: [0.05, 0.05, 0.05], xyz: [0.498, 0.112, 0.03]}
  - {id: O4, shape: box, size: [0.05, 0.05, 0.05], xyz: [0.366, 0.001, 0.03]}
  - {id: O5, shape: box, size: [0.05, 0.05, 0.05], xyz: [0.343, -0.391, 0.03]}
  - {id: O6, shape: box, size: [0.05, 0.05, 0.05], xyz: [0.424, 0.257, 0.03]}
  - {id: O7, shape: box, size: [0.05, 0.05, 0.05], xyz: [0.169, -0.527, 0.03]}
targets: [O1, O2]
