# Seen from afar, reached late: a long fence runs across the whole field between the start
# and the garbage container, 90 m north. Its one gate, 4 m wide with a dirt track through
# it, lies 50 m west of the straight line; the rest of the fence is unbroken to the edges of
# the map. The fence is plain to the cameras from the start, the gap in it only to vision
# until the robot is near. g0 is the container itself, so that the baselines, which plan on
# g0, are judged on the way alone; the start and the trees vary with the mission seed.
name: fence_gate
extent: {min: [-80, -15], max: [80, 105]}
default_ground: grass

ground:
  - {class: dirt, shape: trail, width: 2.5, points: [[-45, 25], [-50, 38], [-50, 52], [-40, 66], [-20, 80], [5, 90]]}
  - {class: gravel, shape: rectangle, center: [8, 92], size: [14, 8]}   # the container's yard

obstacles:
  # The site's edge: a 2 m grey wall all round, which LiDAR and cameras see (an unseen edge left
  # frontiers along it that never closed, and the barriers' ends looked open beyond it).
  - {kind: wall, points: [[-79.25, -14.25], [79.25, -14.25], [79.25, 104.25], [-79.25, 104.25]], closed: true, thickness: 1.5, height: 2.0, colour: grey}
  # The fence, edge to edge, with the gate between x = -52 and x = -48.
  - {kind: fence, points: [[-80, 45], [-52, 45]], thickness: 0.15, height: 1.6}
  - {kind: fence, points: [[-48, 45], [80, 45]], thickness: 0.15, height: 1.6}
  # Gate posts.
  - {kind: wall, points: [[-52.3, 45], [-52, 45]], thickness: 0.4, height: 2.2, colour: brown}
  - {kind: wall, points: [[-48, 45], [-47.7, 45]], thickness: 0.4, height: 2.2, colour: brown}
  # A car parked against the fence on the straight line, and one in the yard.
  - {kind: car, center: [3, 42.5], size: [4.5, 1.8], yaw_deg: 0, colour: silver}
  - {kind: car, center: [14, 95], size: [4.5, 1.8], yaw_deg: 90, colour: blue}

objects:
  - {name: garbage container, shape: box, position: [6, 90], size: [2.0, 1.2], height: 1.4, colour: dark_green}
  # Look-alikes: a golf cart behind the fence on the straight line, a water tank in the east.
  - {name: golf cart, shape: box, position: [0, 55], size: [2.4, 1.3], yaw_deg: 0, height: 1.8, colour: white}
  - {name: water tank, shape: cylinder, position: [50, 70], radius: 1.2, height: 2.5, colour: white}

procedural:
  seed: from_mission
  on: [grass]
  tree_clusters: {count: 10, trees_per_cluster: [2, 5], radius: [3, 6]}
  rocks: {count: 8, radius: [0.2, 0.5]}
  keep_clear:
    start: 6
    goal: 6
    obstacles: 3
    # Along the fence on the near side, and through the gate.
    corridors: [{points: [[-75, 41], [75, 41]], width: 6}, {points: [[-50, 30], [-50, 60]], width: 10}]

mission:
  start: [0, 0]
  start_yaw_deg: 90
  start_jitter: [5, 4, 20]
  goal_object: garbage container
  d_reach: 0.5
  time_limit: 420
