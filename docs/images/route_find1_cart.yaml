# find1 with a rectangular 1.6 x 0.5 m cart instead of the round robot
# (docs/routes.md); the picture docs/images/route_find1_cart.png is drawn from it.
map: ../../data/find1/map.yaml
robot:
  footprint: [[0.8, 0.25], [-0.8, 0.25], [-0.8, -0.25], [0.8, -0.25]]
  footprint_inflation_m: 0.05
  speed_mps: 1.0
  fov_deg: 58
  range_m: 10.0
  rotate_s: 6.0
human:  {radius_m: 0.2, speed_mps: [0.5, 1.2], wait_s: [10, 60], visits: 4}
graph:  {node_spacing_m: 1.5}
destinations:
  - {name: office,  x: 4.5, y: 2.5}
  - {name: studio,  x: 15.0, y: 18.0}
  - {name: kitchen, x: 6.0, y: 8.5}
  - {name: copy,    x: 24.0, y: 2.5}
  - {name: lounge,  x: 34.5, y: 10.25}
  - {name: board,   x: 35.5, y: 18.0}
