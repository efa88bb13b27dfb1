# Seen from afar, reached late: a dirt trail from the start forks after 15 m. The right
# branch points at the orange flag and runs 45 m straight into a thick hedge of bushes
# (untraversable) that closes the whole north-east of the field, from the map's east edge
# to 40 m west of the straight line. The left branch heads north-west, round the hedge's
# west end, and back east to the flag. The hedge stands 1.8 m high (a wall of foliage over
# the bush ground), so it is in plain view from the fork, 40 m before the LiDAR meets it;
# bush ground alone is flat and, from a camera 0.7 m up, under a pixel thick beyond 20 m. g0 is the flag itself, so that the baselines, which plan on g0,
# are judged on the way alone; the start and the trees vary with the mission seed.
name: visible_dead_end
extent: {min: [-80, -15], max: [70, 110]}
default_ground: grass

ground:
  # The hedge: 6-8 m deep, from the east edge to x = -40, ragged on its south side.
  - class: bush
    shape: polygon
    points: [[70, 56], [40, 57], [28, 55.5], [18, 57], [5, 56], [-20, 57.5], [-36, 57], [-40, 59],
             [-40, 64], [-20, 64.5], [10, 63], [40, 64], [70, 63]]
  - {class: dirt, shape: trail, width: 2.2, points: [[0, 1], [0, 15]]}
  # The aligned branch, into the hedge.
  - {class: dirt, shape: trail, width: 2.2, points: [[0, 15], [6, 30], [14, 45], [19, 57]]}
  # The branch that leads round.
  - class: dirt
    shape: trail
    width: 2.2
    points: [[0, 15], [-12, 25], [-30, 38], [-46, 52], [-50, 62], [-46, 72], [-30, 84], [-5, 95],
             [12, 99]]

obstacles:
  # The site's edge: a 2 m grey wall all round, which LiDAR and cameras see (an unseen edge left
  # frontiers along it that never closed, and the barriers' ends looked open beyond it).
  - {kind: wall, points: [[-79.25, -14.25], [69.25, -14.25], [69.25, 109.25], [-79.25, 109.25]], closed: true, thickness: 1.5, height: 2.0, colour: grey}
  # The hedge's foliage, along the middle of the bush ground.
  - {kind: wall, points: [[70, 59.5], [40, 60.5], [18, 60], [5, 59.5], [-20, 61], [-38, 61]],
     thickness: 3.0, height: 1.8, colour: dark_green}
  - {kind: tree, center: [10, 52], radius: 0.4, height: 9}
  - {kind: tree, center: [26, 52], radius: 0.5, height: 10}
  - {kind: rock, center: [-6, 30], radius: 0.5, height: 0.7}

objects:
  - {name: orange flag, shape: cylinder, position: [18, 100], radius: 0.3, height: 2.0, colour: orange}
  # A look-alike at the end of the dead end, and a water tank further west.
  - {name: garbage container, shape: box, position: [23, 53], size: [2.0, 1.2], height: 1.4, colour: dark_green}
  - {name: water tank, shape: cylinder, position: [-60, 90], radius: 1.2, height: 2.5, colour: white}

procedural:
  seed: from_mission
  on: [grass]
  tree_clusters: {count: 10, trees_per_cluster: [2, 5], radius: [3, 6]}
  rocks: {count: 8, radius: [0.2, 0.5]}
  keep_clear:
    start: 6
    goal: 6
    trails: 2
    obstacles: 3
    # Round the hedge's west end.
    corridors: [{points: [[-40, 50], [-50, 62], [-40, 72]], width: 12}]

mission:
  start: [0, 0]
  start_yaw_deg: 90
  start_jitter: [3, 3, 15]
  goal_object: orange flag
  d_reach: 0.5
  time_limit: 440
