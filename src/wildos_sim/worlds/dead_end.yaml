# Q3 (paper: "Evaluating Efficiency of a Navigation Graph"). The robot starts in front of an
# elliptical fence; a dirt trail forks ahead of it. The left branch is shorter and better
# aligned with the goal, but a parked car with a construction fence closes it halfway, in a
# channel between the elliptical fence and dense bushes that reach the edge of the map: a
# dead end. The goal is reached by the longer right branch around the fence.
name: dead_end
extent: {min: [-70, -10], max: [50, 100]}
default_ground: grass

ground:
  # Undergrowth west of the left branch, up to the map's west and north edges.
  - class: bush
    shape: polygon
    points: [[-70, 26], [-34, 26], [-31, 34], [-31.5, 44], [-31, 56], [-32, 66], [-36, 78],
             [-36, 100], [-70, 100]]
  - {class: dirt, shape: trail, width: 2.0, points: [[0, 1], [0, 14]]}
  - class: dirt
    shape: trail
    width: 2.0
    points: [[0, 14], [-12, 19], [-22, 27], [-27.5, 38], [-28, 50], [-27.5, 62], [-25.5, 72],
             [-24.5, 78]]
  - class: dirt
    shape: trail
    width: 2.0
    points: [[0, 14], [12, 19], [22, 27], [27.5, 38], [28, 50], [27.5, 62], [22, 73], [12, 81],
             [0, 85], [-12, 85], [-21, 82]]

obstacles:
  - {kind: fence, shape: ellipse, center: [0, 50], radii: [25, 20], thickness: 0.15, height: 1.5}
  # The block: a car across the left branch, and a fence behind it from the elliptical fence
  # into the bushes, so that nothing gets past on either side of the car.
  - {kind: car, center: [-28.1, 50], size: [4.6, 1.9], yaw_deg: 0, colour: silver}
  - {kind: fence, points: [[-24.9, 51.3], [-32.2, 51.3]], thickness: 0.15, height: 1.2, colour: orange}

objects:
  - {name: garbage container, shape: box, position: [-24.5, 81], size: [2.0, 1.2], height: 1.4, colour: dark_green}

mission:
  start: [0, 0]
  start_yaw_deg: 90
  goal_object: garbage container
  d_reach: 0.5
  time_limit: 900
