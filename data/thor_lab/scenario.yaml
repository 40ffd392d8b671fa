# thor_lab, written by hand: the five goal stations where the recording's
# walks start and end, read off the track ends by eye and rounded to 0.5 m.
# No transitions (uniform) and no paths (generated: shortest plus detours):
# what a user writes who knows the places but not the habits. The learned
# counterpart comes from `foresight learn-habits data/thor_lab/scenario.yaml
# data/thor_lab/recording.csv` (scripts/reproduce-habits.sh).
map: map.yaml
robot:  {radius_m: 0.3, speed_mps: 1.0, fov_deg: 58, range_m: 10.0, rotate_s: 6.0}
human:  {radius_m: 0.2, speed_mps: [0.5, 1.2], wait_s: [10, 60], visits: 4}
sensor: {false_negative: [0.05, 0.15]}
dynamic_obstacles: {count: [1, 3], speed_mps: [0.5, 1.2], radius_m: 0.3}
graph:  {node_spacing_m: 1.5}
destinations:
  - {name: south,     x: 0.5,  y: -3.0}
  - {name: southwest, x: -4.5, y: -4.5}
  - {name: north,     x: 4.5,  y: 7.5}
  - {name: east,      x: 5.5,  y: 3.5}
  - {name: middle,    x: 0.5,  y: 3.5}
