# Q4, second urban run (paper: "Generalization across terrains"). The robot starts on a
# plaza in front of a building; the goal is directly behind it. The straight line leads into
# the building's recessed entrance, a 6 m dead end; the way is round the building, by the
# passage on the left or the service lane with parked cars on the right.
name: behind_building
extent: {min: [-50, -20], max: [50, 70]}
default_ground: grass

ground:
  - {class: asphalt, shape: rectangle, center: [0, -12], size: [100, 8]}   # street
  - {class: concrete, shape: rectangle, center: [0, -6.5], size: [100, 3]} # pavement
  - {class: concrete, shape: rectangle, center: [0, 5], size: [60, 20]}    # front plaza
  - {class: concrete, shape: rectangle, center: [-22, 35], size: [8, 40]}  # west passage
  - {class: asphalt, shape: rectangle, center: [23, 30], size: [10, 50]}   # service lane
  - {class: concrete, shape: rectangle, center: [0, 47.5], size: [52, 25]} # back courtyard

obstacles:
  # The building: two wings and a core, leaving the entrance recess 4 m wide, 6 m deep.
  - {kind: building, center: [-10, 25], size: [16, 20], height: 12, colour: beige}
  - {kind: building, center: [10, 25], size: [16, 20], height: 12, colour: beige}
  - {kind: building, center: [0, 28], size: [4, 14], height: 12, colour: beige}
  - {kind: building, center: [-38, 32.5], size: [24, 45], height: 9, colour: grey}
  - {kind: building, center: [39, 25], size: [22, 40], height: 9, colour: brown}
  - {kind: building, center: [0, 65], size: [100, 10], height: 15, colour: grey}
  - {kind: car, center: [25.5, 22], size: [4.5, 1.8], yaw_deg: 90, colour: white}
  - {kind: car, center: [25.5, 30], size: [4.5, 1.8], yaw_deg: 90, colour: black}
  - {kind: tree, center: [-12, 8], radius: 0.3, height: 7}
  - {kind: tree, center: [12, 8], radius: 0.3, height: 7}
  - {kind: tree, center: [-24, 8], radius: 0.3, height: 7}
  - {kind: tree, center: [24, 8], radius: 0.3, height: 7}

objects:
  - {name: golf cart, shape: box, position: [0, 45], size: [2.4, 1.3], yaw_deg: 0, height: 1.8, colour: white}

mission:
  start: [0, 0]
  start_yaw_deg: 90
  goal_object: golf cart
  d_reach: 0.5
  time_limit: 600
