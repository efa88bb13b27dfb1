# A short object search for the whole-stack rostest (test/stack_object_search.test): the
# golf cart stands 70.7 m from the start, in the front camera's view but beyond LiDAR range
# (50 m); g0 lies 15 m off it, to the north-west. The robot sets out for g0, triangulates
# the cart from its camera masks on the way (the bearing turns as it drives), switches its
# goal to the estimate and drives to the cart. Trees and two distractor objects stand clear
# of the line of sight.
name: short_object_search
extent: {min: [-30, -10], max: [35, 90]}
default_ground: grass

ground:
  - {class: dirt, shape: ellipse, center: [-8, 30], radii: [6, 3], yaw_deg: 70}
  - {class: gravel, shape: trail, points: [[0, -5], [2, 30], [8, 62]], width: 3}

obstacles:
  - {kind: tree, center: [12, 25], radius: 0.4, height: 9}
  - {kind: tree, center: [-10, 50], radius: 0.35, height: 7}
  - {kind: tree, center: [22, 55], radius: 0.45, height: 8}
  - {kind: tree, center: [-20, 15], radius: 0.4, height: 10}
  - {kind: rock, center: [6, 12], radius: 0.5, height: 0.7}

objects:
  - {name: golf cart, shape: box, position: [10, 70], size: [2.4, 1.3], yaw_deg: 0, height: 1.8, colour: white}
  - {name: garbage container, shape: box, position: [-18, 40], size: [2.0, 1.2], height: 1.4}
  - {name: orange flag, shape: cylinder, position: [26, 20], radius: 0.3, height: 2.0}

mission:
  start: [0, 0]
  start_yaw_deg: 90
  goal_object: golf cart
  prior_goal: [-3, 77.5]
  d_reach: 0.5
  time_limit: 200
