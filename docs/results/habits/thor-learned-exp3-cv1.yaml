# Learned by `foresight learn-habits` (docs/habits.md) from
#   data/thor_lab/exp3/recording.csv
# (tracks not starting in [53.3 s, 121.6 s))
# on data/thor_lab/exp3/scenario.yaml: 5 destinations, 37 walks, 10 typical paths.
# Destinations: DBSCAN of track ends (10 cut by the recording left out) and stay points, radius 1 m, at least 4 points around a core one; transitions smoothed with pseudo-count 1 (add-one) (auto: the counted prior scored -1.571 against uniform -1.609 on held-out walks).
map: ../../../data/thor_lab/map.yaml
robot: {radius_m: 0.3, speed_mps: 1.0, fov_deg: 58, range_m: 10.0, rotate_s: 6.0}
human: {radius_m: 0.2, speed_mps: [0.87, 1.12], wait_s: [5, 8.2], visits: 4}
sensor: {false_negative: [0.05, 0.15]}
dynamic_obstacles: {count: [1, 3], speed_mps: [0.5, 1.2], radius_m: 0.3}
graph: {node_spacing_m: 1.5}
destinations:
  - {name: goal_1, x: 0.875, y: -2.575}
  - {name: goal_2, x: -4.075, y: -5.075}
  - {name: goal_3, x: 4.775, y: 7.125}
  - {name: goal_4, x: 5.675, y: 3.475}
  - {name: goal_5, x: 0.375, y: 3.425}
transitions:
  goal_1: {goal_2: 0.3, goal_3: 0.5, goal_4: 0.1, goal_5: 0.1}
  goal_2: {goal_1: 0.0909, goal_3: 0.4546, goal_4: 0.3636, goal_5: 0.0909}
  goal_3: {goal_1: 0.3637, goal_2: 0.1818, goal_4: 0.0909, goal_5: 0.3636}
  goal_4: {goal_1: 0.6666, goal_2: 0.2222, goal_3: 0.0556, goal_5: 0.0556}
  goal_5: {goal_1: 0.1429, goal_2: 0.1429, goal_3: 0.5713, goal_4: 0.1429}
paths:
  - {from: goal_1, to: goal_2, weight: 2, points: [[0.5, -2.5], [-0.575, -3.425], [-1.575, -4.275], [-2.875, -5.375], [-4, -5]]}
  - {from: goal_1, to: goal_3, weight: 4, points: [[0.5, -2.5], [-0.075, -0.425], [-0.175, -0.125], [-0.098, 2.316], [1.244, 2.929], [2.715, 3.081], [2.275, 5.375], [3.425, 6.375], [4.488, 6.174], [4.5, 7.5]]}
  - {from: goal_2, to: goal_3, weight: 4, points: [[-4, -5], [-4.275, -2.825], [-2.575, -2.975], [-3.625, -1.575], [-2.154, -1.446], [-1.878, 0.009], [-1.185, 1.31], [-0.098, 2.316], [0.5, 3.5], [1.244, 2.929], [1.275, 4.525], [2.275, 5.375], [3.425, 6.375], [4.5, 7.5]]}
  - {from: goal_2, to: goal_4, weight: 3, points: [[-4, -5], [-4.275, -2.825], [-2.575, -2.975], [-2.154, -1.446], [-0.884, -1.726], [-0.075, -0.425], [1.822, -0.994], [2.644, 0.176], [2.917, 1.613], [4.225, 2.625], [5.5, 3.5]]}
  - {from: goal_3, to: goal_1, weight: 3, points: [[4.5, 7.5], [4.488, 6.174], [4.376, 4.575], [2.275, 5.375], [2.715, 3.081], [1.244, 2.929], [1.525, 1.375], [2.644, 0.176], [1.822, -0.994], [0.5, -2.5]]}
  - {from: goal_3, to: goal_2, weight: 1, points: [[4.5, 7.5], [4.488, 6.174], [4.376, 4.575], [2.275, 5.375], [2.715, 3.081], [1.244, 2.929], [-0.098, 2.316], [-1.185, 1.31], [-1.878, 0.009], [-2.154, -1.446], [-3.625, -1.575], [-4.275, -2.825], [-4, -5]]}
  - {from: goal_3, to: goal_5, weight: 3, points: [[4.5, 7.5], [4.488, 6.174], [3.425, 6.375], [4.376, 4.575], [2.275, 5.375], [2.715, 3.081], [1.275, 4.525], [1.244, 2.929], [0.5, 3.5]]}
  - {from: goal_4, to: goal_1, weight: 11, points: [[5.5, 3.5], [4.225, 2.625], [2.917, 1.613], [2.644, 0.176], [1.822, -0.994], [2.025, -2.275], [0.5, -2.5]]}
  - {from: goal_4, to: goal_2, weight: 3, points: [[5.5, 3.5], [4.225, 2.625], [2.917, 1.613], [2.644, 0.176], [1.822, -0.994], [0.5, -2.5], [-0.575, -3.425], [-1.575, -4.275], [-2.875, -5.375], [-4, -5]]}
  - {from: goal_5, to: goal_3, weight: 3, points: [[0.5, 3.5], [1.275, 4.525], [2.275, 5.375], [3.425, 6.375], [4.5, 7.5]]}
