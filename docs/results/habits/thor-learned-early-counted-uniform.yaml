# Learned by `foresight learn-habits` (docs/habits.md) from
#   data/thor_lab/recording.csv
# (tracks starting before 180 s)
# on data/thor_lab/scenario.yaml: 5 destinations, 31 walks, 11 typical paths.
# Destinations: DBSCAN of track ends (6 cut by the recording left out) and stay points, radius 1 m, at least 3 points around a core one; transitions smoothed with pseudo-count 1 (add-one).
# Waits: only 1 observed (< 3), so human.wait_s is the input's.
map: ../../../data/thor_lab/map.yaml
robot: {radius_m: 0.3, speed_mps: 1.0, fov_deg: 58, range_m: 10.0, rotate_s: 6.0}
human: {radius_m: 0.2, speed_mps: [0.72, 1.17], wait_s: [10, 60], visits: 4}
sensor: {false_negative: [0.05, 0.15]}
dynamic_obstacles: {count: [1, 3], speed_mps: [0.5, 1.2], radius_m: 0.3}
graph: {node_spacing_m: 1.5}
destinations:
  - {name: goal_1, x: 1.125, y: -2.525}
  - {name: goal_2, x: -4.275, y: -4.875}
  - {name: goal_3, x: 5.575, y: 3.725}
  - {name: goal_4, x: 0.375, y: 3.425}
  - {name: goal_5, x: 4.575, y: 7.075}
paths:
  - {from: goal_1, to: goal_2, weight: 1, points: [[0.5, -3], [0.597, -1.757], [-0.225, -0.225], [-1.185, 1.31], [-1.878, 0.009], [-2.154, -1.446], [-3.875, -2.575], [-4.5, -4.5]]}
  - {from: goal_1, to: goal_3, weight: 1, points: [[0.5, -3], [0.597, -1.757], [1.822, -0.994], [2.644, 0.176], [4.175, 0.925], [4.225, 2.625], [5.5, 3.5]]}
  - {from: goal_1, to: goal_5, weight: 4, points: [[0.5, -3], [0.597, -1.757], [1.822, -0.994], [2.644, 0.176], [1.525, 1.375], [2.715, 3.081], [4.376, 4.575], [4.488, 6.174], [4.5, 7.5]]}
  - {from: goal_2, to: goal_3, weight: 5, points: [[-4.5, -4.5], [-2.575, -3.275], [-2.154, -1.446], [-0.884, -1.726], [-0.225, -0.225], [-0.175, 0.675], [0.175, 1.075], [0.525, 1.325], [0.725, 1.375], [1.525, 1.375], [2.715, 3.081], [4.225, 2.625], [5.5, 3.5]]}
  - {from: goal_2, to: goal_5, weight: 2, points: [[-4.5, -4.5], [-3.875, -2.575], [-2.575, -3.275], [-2.154, -1.446], [-0.884, -1.726], [-0.225, -0.225], [1.822, -0.994], [1.525, 1.375], [2.917, 1.613], [2.715, 3.081], [4.376, 4.575], [4.488, 6.174], [4.5, 7.5]]}
  - {from: goal_3, to: goal_1, weight: 3, points: [[5.5, 3.5], [4.225, 2.625], [2.917, 1.613], [2.644, 0.176], [1.822, -0.994], [2.025, -2.275], [0.5, -3]]}
  - {from: goal_3, to: goal_2, weight: 5, points: [[5.5, 3.5], [4.225, 2.625], [2.917, 1.613], [2.644, 0.176], [1.822, -0.994], [0.597, -1.757], [-0.884, -1.726], [-1.025, -3.375], [-2.575, -3.275], [-3.025, -5.525], [-4.5, -4.5]]}
  - {from: goal_3, to: goal_4, weight: 1, points: [[5.5, 3.5], [5.759, 4.485], [4.376, 4.575], [2.715, 3.081], [1.275, 4.525], [0.5, 3.5]]}
  - {from: goal_4, to: goal_3, weight: 2, points: [[0.5, 3.5], [1.275, 4.525], [2.715, 3.081], [4.376, 4.575], [5.5, 3.5]]}
  - {from: goal_4, to: goal_5, weight: 4, points: [[0.5, 3.5], [1.275, 4.525], [2.275, 5.375], [3.425, 6.375], [4.5, 7.5]]}
  - {from: goal_5, to: goal_2, weight: 3, points: [[4.5, 7.5], [3.425, 6.375], [2.275, 5.375], [1.275, 4.525], [0.5, 3.5], [-0.098, 2.316], [-1.275, 2.325], [-1.185, 1.31], [-2.225, 1.475], [-1.878, 0.009], [-2.154, -1.446], [-3.875, -2.575], [-5.175, -2.775], [-4.5, -4.5]]}
