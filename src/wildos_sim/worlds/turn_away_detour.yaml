# Seen from afar, reached late: the robot starts in a cul-de-sac facing the golf cart, 75 m
# north. A row of buildings 25 m ahead closes the way north, and two hedges run 55 m south
# from its ends, so the pocket opens only behind the robot. The way to the cart begins by
# turning away from it: south out of the pocket onto a road, round the west hedge and up a
# lane to the plaza behind the buildings. The buildings and the hedges (1.8 m high) stand in
# plain view; the pocket's closed end is in the LiDAR's reach only near it. Start, g0
# (15-30 m off the cart) and the trees vary with the mission seed.
name: turn_away_detour
extent: {min: [-65, -50], max: [60, 95]}
default_ground: grass

ground:
  # The pocket's sides: hedges of bush, 3 m thick, from the building row to y = -30.
  - {class: bush, shape: rectangle, center: [-31.5, -2.5], size: [3, 55]}
  - {class: bush, shape: rectangle, center: [31.5, -2.5], size: [3, 55]}
  - {class: asphalt, shape: rectangle, center: [-2.5, -38], size: [125, 7]}    # the road south
  - {class: concrete, shape: rectangle, center: [-48, 21], size: [6, 125]}     # the lane west
  - {class: concrete, shape: rectangle, center: [0, 62], size: [70, 26]}       # the plaza

obstacles:
  # The site's edge: a 2 m grey wall all round, which LiDAR and cameras see (an unseen edge left
  # frontiers along it that never closed, and the barriers' ends looked open beyond it).
  - {kind: wall, points: [[-64.25, -49.25], [59.25, -49.25], [59.25, 94.25], [-64.25, 94.25]], closed: true, thickness: 1.5, height: 2.0, colour: grey}
  # The hedges' foliage, 1.8 m high over their bush ground: from a camera 0.7 m up, bush
  # ground alone is flat and under a pixel thick beyond 20 m.
  - {kind: wall, points: [[-31.5, 25], [-31.5, -30]], thickness: 2.5, height: 1.8, colour: dark_green}
  - {kind: wall, points: [[31.5, 25], [31.5, -30]], thickness: 2.5, height: 1.8, colour: dark_green}
  # The building row, end to end with no gap, 25-45 m north of the start.
  - {kind: building, center: [-20, 35], size: [26, 20], height: 14, colour: grey}
  - {kind: building, center: [4, 35], size: [22, 20], height: 18, colour: beige}
  - {kind: building, center: [24, 35], size: [18, 20], height: 12, colour: brown}
  # Past the east hedge a wall closes the way round the east, to the map's edge.
  - {kind: wall, points: [[33, 30], [60, 30]], thickness: 0.3, height: 2.5}
  - {kind: car, center: [-20, -37], size: [4.5, 1.8], yaw_deg: 0, colour: red}
  - {kind: car, center: [-48, 40], size: [4.5, 1.8], yaw_deg: 90, colour: white}
  - {kind: tree, center: [-12, 55], radius: 0.4, height: 8}
  - {kind: tree, center: [14, 55], radius: 0.4, height: 8}

objects:
  - {name: golf cart, shape: box, position: [0, 75], size: [2.4, 1.3], yaw_deg: 0, height: 1.8, colour: white}
  # Look-alikes in the pocket and on the road.
  - {name: garbage container, shape: box, position: [-20, 20], size: [2.0, 1.2], height: 1.4, colour: dark_green}
  - {name: water tank, shape: cylinder, position: [40, -44], radius: 1.2, height: 2.5, colour: white}

procedural:
  seed: from_mission
  on: [grass]
  tree_clusters: {count: 8, trees_per_cluster: [2, 5], radius: [3, 6]}
  rocks: {count: 6, radius: [0.2, 0.5]}
  keep_clear:
    start: 6
    goal: 6
    obstacles: 3
    # Out of the pocket and round the west hedge.
    corridors: [{points: [[0, 0], [0, -33], [-40, -36], [-44, 0]], width: 10}]

mission:
  start: [0, 0]
  start_yaw_deg: 90
  start_jitter: [6, 4, 20]
  goal_object: golf cart
  prior_goal_error: [15, 30]
  d_reach: 0.5
  time_limit: 500
