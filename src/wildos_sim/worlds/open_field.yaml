# Sanity world: an open grass field with a few trees; the orange flag stands 40 m ahead.
name: open_field
extent: {min: [-30, -15], max: [30, 60]}
default_ground: grass

ground:
  - {class: water, shape: circle, center: [-18, 20], radius: 4}
  - {class: bush, shape: ellipse, center: [14, 26], radii: [3, 1.8], yaw_deg: 30}
  - {class: dirt, shape: ellipse, center: [4, 10], radii: [5, 3], yaw_deg: -20}

obstacles:
  - {kind: tree, center: [-6, 9], radius: 0.4, height: 9}
  - {kind: tree, center: [7, 15], radius: 0.35, height: 7}
  - {kind: tree, center: [1.8, 21], radius: 0.4, height: 8}
  - {kind: tree, center: [-9, 27], radius: 0.5, height: 10}
  - {kind: tree, center: [8, 33], radius: 0.3, height: 6}
  - {kind: tree, center: [-3, 47], radius: 0.45, height: 9}
  - {kind: tree, center: [14, 5], radius: 0.4, height: 8}
  - {kind: rock, center: [-4, 18], radius: 0.5, height: 0.7}

objects:
  - {name: orange flag, shape: cylinder, position: [0, 40], radius: 0.3, height: 2.0, colour: orange}

mission:
  start: [0, 0]
  start_yaw_deg: 90
  goal_object: orange flag
  d_reach: 0.5
  time_limit: 300
