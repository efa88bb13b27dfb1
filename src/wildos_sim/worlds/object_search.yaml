# Q1 (paper: "Object-Search Experiments"). The robot starts inside an alley between two
# buildings, drives out onto the main road, turns north and stops beneath a large sign about
# 150 m later. The prior goal g0 is 17.7 m north-west of the sign. Other objects stand about
# as distractors for the open-vocabulary search; trees are scattered east of the road.
name: object_search
extent: {min: [-60, -30], max: [45, 150]}
default_ground: grass

ground:
  - {class: asphalt, shape: rectangle, center: [5, 60], size: [10, 180]}      # main road
  - {class: concrete, shape: rectangle, center: [-1.5, 60], size: [3, 180]}   # pavements
  - {class: concrete, shape: rectangle, center: [11.5, 60], size: [3, 180]}
  - {class: concrete, shape: rectangle, center: [-29, 0], size: [52, 5]}      # the alley

obstacles:
  - {kind: building, center: [-29, 14.25], size: [52, 23.5], height: 9, colour: beige}   # alley, north side
  - {kind: building, center: [-29, -14.25], size: [52, 23.5], height: 9, colour: beige}  # alley, south side
  - {kind: building, center: [-57.5, 0], size: [5, 52], height: 9, colour: grey}        # alley, closed end
  - {kind: building, center: [-21.5, 55], size: [37, 46], height: 14, colour: brown}
  - {kind: building, center: [-21.5, 112], size: [37, 56], height: 11, colour: grey}
  - {kind: car, center: [2.5, 60], size: [4.5, 1.8], yaw_deg: 90, colour: red}
  - {kind: car, center: [7.5, 85], size: [4.5, 1.8], yaw_deg: 90, colour: silver}

objects:
  - {name: red sign with a logo, shape: sign, position: [15.5, 108], size: [2.4, 0.15], height: 3.0, yaw_deg: 0, colour: red}
  - {name: garbage container, shape: box, position: [-6, 29], size: [2.0, 1.2], height: 1.4, colour: dark_green}
  - {name: golf cart, shape: box, position: [20, 40], size: [2.4, 1.3], yaw_deg: 90, height: 1.8, colour: white}
  - {name: orange flag, shape: cylinder, position: [28, 125], radius: 0.3, height: 2.0, colour: orange}

procedural:
  seed: 11
  area: {min: [16, -30], max: [45, 150]}
  on: [grass]
  tree_clusters: {count: 14, trees_per_cluster: [2, 6], radius: [3, 6]}
  rocks: {count: 10, radius: [0.2, 0.5]}
  keep_clear: {start: 5, goal: 6, obstacles: 2.5}

mission:
  start: [-38, 0]
  start_yaw_deg: 0
  goal_object: red sign with a logo
  prior_goal: [3, 120.5]
  d_reach: 0.5
  time_limit: 900
