# Laid out by scripts/design_scene.py (search fig1_planar, seed 3); score 6.5 against the paper's narrative.
# differs: O1/R1: want ['O4'], got ['O6']
# differs: O2/R1: want ['O6'], got []
# differs: extra explored nodes ['O6']
# differs: steps [('remove O4', 'remove O6'), ('grasp O1', 'grasp O2')]
name: fig1_planar
robot: planar_dual
seed: 1
objects:
  - {id: O1, shape: box, size: [0.05, 0.05, 0.05], xyz: [0.544, -0.110, 0.03]}
  - {id: O2, shape: box, size: [0.05, 0.05, 0.05], xyz: [0.494, 0.157, 0.03]}
  - {id: O4, shape: box, size: [0.05, 0.05, 0.05], xyz: [0.421, 0.061, 0.03]}
  - {id: O5, shape: box, size: [0.05, 0.05, 0.05], xyz: [0.354, -0.398, 0.03]}
  - {id: O6, shape: box, size: [0.05, 0.05, 0.05], xyz: [0.313, 0.279, 0.03]}
  - {id: O7, shape: box, size: [0.05, 0.05, 0.05], xyz: [0.269, -0.533, 0.03]}
targets: [O1, O2]
