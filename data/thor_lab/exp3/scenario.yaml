# thor_lab, experiment 3 (another layout of the same lab), written by hand:
# the five goal stations where exp-3-run-2's walks start, end and dwell, read
# by eye off a plot of its track starts, ends and stays over the room and
# rounded to 0.5 m, before `learn-habits` ran on this recording (README.md).
# The map is experiment 1's (../map.yaml): experiment 3's obstacle layout is
# not in the source repository's text files; 12 of the recording's 2721
# samples fall in experiment 1's obstacles (learn-habits --json:
# samples_off_free_space). No transitions (uniform), no
# paths (generated): what a user writes who knows the places, not the habits.
map: ../map.yaml
robot:  {radius_m: 0.3, speed_mps: 1.0, fov_deg: 58, range_m: 10.0, rotate_s: 6.0}
human:  {radius_m: 0.2, speed_mps: [0.5, 1.2], wait_s: [10, 60], visits: 4}
sensor: {false_negative: [0.05, 0.15]}
dynamic_obstacles: {count: [1, 3], speed_mps: [0.5, 1.2], radius_m: 0.3}
graph:  {node_spacing_m: 1.5}
destinations:
  - {name: south,     x: 0.5,  y: -2.5}
  - {name: southwest, x: -4.0, y: -5.0}
  - {name: north,     x: 4.5,  y: 7.5}
  - {name: east,      x: 5.5,  y: 3.5}
  - {name: middle,    x: 0.5,  y: 3.5}
