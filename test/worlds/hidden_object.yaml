# The search around g0 (test/prior_goal_search_mission.test): g0 lies 12 m short of a golf
# cart that stands behind a 3 m high wall, so the cameras never see the cart on the way to
# g0 nor from g0 itself. Without the search the robot stops at g0; with it, the robot
# drives the rings around g0, sees the cart past the wall's end and drives to it.
name: hidden_object
extent: {min: [-30, -10], max: [30, 70]}
default_ground: grass

ground:
  - {class: gravel, shape: trail, points: [[0, -5], [0, 40]], width: 3}

obstacles:
  - {kind: building, center: [0, 46], size: [16, 1.5], height: 3, colour: grey}
  - {kind: tree, center: [-15, 20], radius: 0.4, height: 8}
  - {kind: rock, center: [12, 15], radius: 0.5, height: 0.7}

objects:
  - {name: golf cart, shape: box, position: [0, 52], size: [2.4, 1.3], yaw_deg: 0, height: 1.8, colour: white}

mission:
  start: [0, 0]
  start_yaw_deg: 90
  goal_object: golf cart
  prior_goal: [0, 40]
  d_reach: 0.5
  time_limit: 400
