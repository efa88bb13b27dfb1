# Seen from afar, reached late: a river of water (untraversable) runs across the whole field
# between the start and the water tank on the far bank, 100 m north. The only crossing is a
# railed bridge 60 m east of the straight line, in plain view of the start, with a dirt track
# on the far bank from the bridge to the tank. The LiDAR shows the river bank only within
# 10 m; vision shows the bridge and the track from the start. A robot that drives straight
# at g0 meets the bank and has to search along it. Start, g0 (15-30 m off the tank) and the
# trees vary with the mission seed.
name: river_crossing
extent: {min: [-80, -15], max: [80, 115]}
default_ground: grass

ground:
  # The river, bank to bank across the extent, a little wider in the west.
  - class: water
    shape: polygon
    points: [[-80, 43], [-40, 44], [0, 45], [40, 44.5], [80, 45], [80, 55], [40, 55.5],
             [0, 55], [-40, 57], [-80, 58]]
  - {class: concrete, shape: rectangle, center: [60, 50], size: [5, 16]}  # the bridge deck
  - {class: dirt, shape: trail, width: 2.5, points: [[60, 58], [52, 70], [34, 84], [14, 96], [4, 100]]}
  - {class: sand, shape: ellipse, center: [-30, 38], radii: [12, 3]}      # a beach on the near bank

obstacles:
  # The site's edge: a 2 m grey wall all round, which LiDAR and cameras see (an unseen edge left
  # frontiers along it that never closed, and the barriers' ends looked open beyond it).
  - {kind: wall, points: [[-79.25, -14.25], [79.25, -14.25], [79.25, 114.25], [-79.25, 114.25]], closed: true, thickness: 1.5, height: 2.0, colour: grey}
  # Railings along the deck, from bank to bank.
  - {kind: fence, points: [[57.4, 42.5], [57.4, 57.5]], thickness: 0.15, height: 1.1, colour: brown}
  - {kind: fence, points: [[62.6, 42.5], [62.6, 57.5]], thickness: 0.15, height: 1.1, colour: brown}
  - {kind: tree, center: [-12, 38], radius: 0.4, height: 9}
  - {kind: tree, center: [22, 36], radius: 0.35, height: 8}
  - {kind: rock, center: [8, 40], radius: 0.6, height: 0.8}

objects:
  - {name: water tank, shape: cylinder, position: [0, 100], radius: 1.2, height: 2.5, colour: white}
  # A look-alike on the near bank, and a flag on the far one.
  - {name: garbage container, shape: box, position: [-45, 30], size: [2.0, 1.2], height: 1.4, colour: dark_green}
  - {name: orange flag, shape: cylinder, position: [-35, 80], radius: 0.3, height: 2.0, colour: orange}

procedural:
  seed: from_mission
  on: [grass]
  tree_clusters: {count: 10, trees_per_cluster: [2, 5], radius: [3, 6]}
  rocks: {count: 8, radius: [0.2, 0.5]}
  keep_clear:
    start: 6
    goal: 6
    obstacles: 3
    # The approach to the bridge and the banks next to it stay open.
    corridors: [{points: [[0, 0], [60, 36], [60, 64]], width: 10}]

mission:
  start: [0, 0]
  start_yaw_deg: 90
  start_jitter: [5, 4, 20]
  goal_object: water tank
  prior_goal_error: [15, 30]
  d_reach: 0.5
  time_limit: 480
