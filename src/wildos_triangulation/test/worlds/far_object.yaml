# Object search beyond the depth horizon, short: the water tank stands 62 m ahead of the
# start, visible from it but beyond LiDAR range (50 m); g0 lies 25 m off it, to the
# north-west. The robot sets out for g0, triangulates the tank on the way (the bearing
# changes as it drives) and turns to it. Trees and a distractor stand clear of the views.
name: far_object
extent: {min: [-40, -10], max: [30, 80]}
default_ground: grass

ground:
  - {class: dirt, shape: ellipse, center: [-6, 24], radii: [6, 3], yaw_deg: 60}

obstacles:
  - {kind: tree, center: [12, 20], radius: 0.4, height: 9}
  - {kind: tree, center: [16, 46], radius: 0.35, height: 7}
  - {kind: tree, center: [-30, 18], radius: 0.45, height: 8}
  - {kind: tree, center: [10, 72], radius: 0.4, height: 10}
  - {kind: rock, center: [8, 8], radius: 0.5, height: 0.7}

objects:
  - {name: water tank, shape: cylinder, position: [0, 62], radius: 1.2, height: 2.5, colour: white}
  - {name: golf cart, shape: box, position: [20, 30], size: [2.4, 1.3], yaw_deg: 90, height: 1.8}

mission:
  start: [0, 0]
  start_yaw_deg: 90
  goal_object: water tank
  prior_goal: [-22, 50]
  d_reach: 0.5
  time_limit: 300
