# Learned by `foresight learn-habits` (docs/habits.md) from
#   data/thor_lab/exp3/recording.csv
# on data/thor_lab/exp3/scenario.yaml: 4 destinations, 7 walks, 3 typical paths.
# Destinations: DBSCAN of track ends (none left out) and stay points, radius 1 m, at least 3 points around a core one; transitions smoothed with pseudo-count 1 (add-one), then balanced (Sinkhorn-Knopp) so that every destination is equally likely a priori (auto: too few walks to trust a counted prior).
map: ../../../data/thor_lab/map.yaml
robot: {radius_m: 0.3, speed_mps: 1.0, fov_deg: 58, range_m: 10.0, rotate_s: 6.0}
human: {radius_m: 0.2, speed_mps: [0.72, 1.08], wait_s: [5, 8.2], visits: 4}
sensor: {false_negative: [0.05, 0.15]}
dynamic_obstacles: {count: [1, 3], speed_mps: [0.5, 1.2], radius_m: 0.3}
graph: {node_spacing_m: 1.5}
destinations:
  - {name: goal_1, x: 5.025, y: 5.625}
  - {name: goal_2, x: 0.975, y: -2.525}
  - {name: goal_3, x: -4.125, y: -4.875}
  - {name: goal_4, x: 0.425, y: 3.575}
paths:
  - {from: goal_2, to: goal_3, weight: 4, points: [[0.5, -2.5], [-0.575, -3.425], [-1.575, -4.275], [-2.875, -5.375], [-4, -5]]}
  - {from: goal_4, to: goal_1, weight: 2, points: [[0.5, 3.5], [1.275, 4.525], [2.275, 5.375], [4.376, 4.575], [4.488, 6.174]]}
  - {from: goal_4, to: goal_2, weight: 1, points: [[0.5, 3.5], [-0.098, 2.316], [-1.185, 1.31], [-0.075, -0.425], [1.822, -0.994], [2.025, -2.275], [0.5, -2.5]]}
