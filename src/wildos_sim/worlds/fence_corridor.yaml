# Q2 (paper: "Evaluating Efficiency of Vision-Based Scoring"). The robot starts 50 m in
# front of a circular fence (A) with the goal behind it. A second circular fence (B) to its
# left leaves a ~3 m corridor between the two; the field is otherwise open. After the
# corridor a dirt trail forks three ways; the rightmost branch leads to the goal.
name: fence_corridor
extent: {min: [-60, -10], max: [45, 135]}
default_ground: grass

ground:
  # Through the corridor (narrowest at y = 72, x = -17.5) to the tri-fork at (-18, 90).
  - {class: dirt, shape: trail, width: 2.0, points: [[-15, 50], [-17.5, 62], [-17.5, 82], [-18, 90]]}
  - {class: dirt, shape: trail, width: 1.8, points: [[-18, 90], [-30, 100], [-42, 112], [-50, 122]]}
  - {class: dirt, shape: trail, width: 1.8, points: [[-18, 90], [-19, 105], [-21, 125]]}
  - {class: dirt, shape: trail, width: 1.8, points: [[-18, 90], [-13, 98], [-7.5, 104.5]]}

obstacles:
  # Centre distance 38 m = 22 + 15 + 3: the two fence lines are 3 m apart at the pinch.
  - {kind: fence, shape: circle, center: [6, 72], radius: 22, thickness: 0.15, height: 1.5}
  - {kind: fence, shape: circle, center: [-34, 72], radius: 15, thickness: 0.15, height: 1.5}

objects:
  - {name: water tank, shape: cylinder, position: [-5, 108], radius: 1.2, height: 2.5, colour: white}

mission:
  start: [0, 0]
  start_yaw_deg: 90
  goal_object: water tank
  d_reach: 0.5
  time_limit: 600
