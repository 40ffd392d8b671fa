# Learned by `foresight learn-habits` (docs/habits.md) from
#   data/thor_lab/exp3/recording.csv
# (tracks not starting in [111.6 s, 179.9 s))
# on data/thor_lab/exp3/scenario.yaml: 6 destinations, 54 walks, 15 typical paths.
# Destinations: DBSCAN of track ends (10 cut by the recording left out) and stay points, radius 1 m, at least 4 points around a core one; transitions smoothed with pseudo-count 1 (add-one) (auto: the counted prior scored -1.779 against uniform -1.792 on held-out walks).
map: ../../../data/thor_lab/map.yaml
robot: {radius_m: 0.3, speed_mps: 1.0, fov_deg: 58, range_m: 10.0, rotate_s: 6.0}
human: {radius_m: 0.2, speed_mps: [0.85, 1.14], wait_s: [3.5, 6.5], visits: 4}
sensor: {false_negative: [0.05, 0.15]}
dynamic_obstacles: {count: [1, 3], speed_mps: [0.5, 1.2], radius_m: 0.3}
graph: {node_spacing_m: 1.5}
destinations:
  - {name: goal_1, x: -4.075, y: -5.025}
  - {name: goal_2, x: 1.425, y: -2.175}
  - {name: goal_3, x: 4.775, y: 7.175}
  - {name: goal_4, x: 5.675, y: 3.475}
  - {name: goal_5, x: 0.325, y: 3.425}
  - {name: goal_6, x: 0.075, y: -3.325}
transitions:
  goal_1: {goal_2: 0.0667, goal_3: 0.4666, goal_4: 0.1333, goal_5: 0.0667, goal_6: 0.2667}
  goal_2: {goal_1: 0.3, goal_3: 0.3, goal_4: 0.1, goal_5: 0.2, goal_6: 0.1}
  goal_3: {goal_1: 0.2, goal_2: 0.1, goal_4: 0.1, goal_5: 0.5, goal_6: 0.1}
  goal_4: {goal_1: 0.2, goal_2: 0.56, goal_3: 0.04, goal_5: 0.04, goal_6: 0.16}
  goal_5: {goal_1: 0.1, goal_2: 0.2, goal_3: 0.5, goal_4: 0.1, goal_6: 0.1}
  goal_6: {goal_1: 0.6429, goal_2: 0.0714, goal_3: 0.1429, goal_4: 0.0714, goal_5: 0.0714}
paths:
  - {from: goal_1, to: goal_3, weight: 6, points: [[-4, -5], [-2.575, -2.975], [-3.625, -1.575], [-2.154, -1.446], [-1.878, 0.009], [-1.185, 1.31], [-0.098, 2.316], [0.5, 3.5], [1.275, 4.525], [2.275, 5.375], [3.425, 6.375], [4.5, 7.5]]}
  - {from: goal_1, to: goal_4, weight: 1, points: [[-4, -5], [-2.875, -5.375], [-1.575, -4.275], [-0.575, -3.425], [0.5, -2.5], [1.822, -0.994], [2.644, 0.176], [4.175, 0.925], [4.225, 2.625], [5.5, 3.5]]}
  - {from: goal_1, to: goal_6, weight: 3, points: [[-4, -5], [-2.875, -5.375], [-1.575, -4.275], [-0.575, -3.425]]}
  - {from: goal_2, to: goal_1, weight: 2, points: [[2.025, -2.275], [0.5, -2.5], [-0.884, -1.726], [-2.154, -1.446], [-2.575, -2.975], [-4.275, -2.825], [-4, -5]]}
  - {from: goal_2, to: goal_3, weight: 2, points: [[2.025, -2.275], [1.822, -0.994], [2.644, 0.176], [1.525, 1.375], [2.917, 1.613], [2.715, 3.081], [4.376, 4.575], [3.425, 6.375], [4.488, 6.174], [4.5, 7.5]]}
  - {from: goal_2, to: goal_5, weight: 1, points: [[2.025, -2.275], [1.822, -0.994], [2.644, 0.176], [1.525, 1.375], [1.244, 2.929], [0.5, 3.5]]}
  - {from: goal_3, to: goal_1, weight: 1, points: [[4.5, 7.5], [4.488, 6.174], [4.376, 4.575], [2.275, 5.375], [2.715, 3.081], [1.244, 2.929], [-0.098, 2.316], [-1.185, 1.31], [-1.878, 0.009], [-2.154, -1.446], [-3.625, -1.575], [-4.275, -2.825], [-4, -5]]}
  - {from: goal_3, to: goal_5, weight: 4, points: [[4.5, 7.5], [4.488, 6.174], [3.425, 6.375], [2.275, 5.375], [1.275, 4.525], [0.5, 3.5]]}
  - {from: goal_4, to: goal_1, weight: 4, points: [[5.5, 3.5], [4.225, 2.625], [2.917, 1.613], [2.644, 0.176], [1.822, -0.994], [0.5, -2.5], [-0.575, -3.425], [-1.575, -4.275], [-2.875, -5.375], [-4, -5]]}
  - {from: goal_4, to: goal_2, weight: 13, points: [[5.5, 3.5], [4.225, 2.625], [2.917, 1.613], [2.644, 0.176], [1.822, -0.994], [2.025, -2.275]]}
  - {from: goal_4, to: goal_6, weight: 3, points: [[5.5, 3.5], [4.225, 2.625], [2.917, 1.613], [2.644, 0.176], [1.822, -0.994], [0.5, -2.5], [-0.575, -3.425]]}
  - {from: goal_5, to: goal_2, weight: 1, points: [[0.5, 3.5], [-0.098, 2.316], [-1.185, 1.31], [-0.075, -0.425], [1.822, -0.994], [2.025, -2.275]]}
  - {from: goal_5, to: goal_3, weight: 4, points: [[0.5, 3.5], [1.275, 4.525], [2.275, 5.375], [3.425, 6.375], [4.5, 7.5]]}
  - {from: goal_6, to: goal_1, weight: 8, points: [[-0.575, -3.425], [-1.575, -4.275], [-2.875, -5.375], [-4, -5]]}
  - {from: goal_6, to: goal_3, weight: 1, points: [[-0.575, -3.425], [0.5, -2.5], [1.822, -0.994], [2.644, 0.176], [1.525, 1.375], [1.244, 2.929], [2.715, 3.081], [2.275, 5.375], [3.425, 6.375], [4.5, 7.5]]}
