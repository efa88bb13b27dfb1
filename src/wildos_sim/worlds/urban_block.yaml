# Q4, first urban run (paper: "Generalization across terrains"). The goal stands in a
# courtyard in the middle of a cluster of buildings. The straight road north leads to the
# courtyard's entrance below the northernmost building, but a fence and a parked car close
# the road. The way in is the alley between the two buildings east of the road, then the
# back lane and the passage into the courtyard.
name: urban_block
extent: {min: [-40, -15], max: [60, 110]}
default_ground: grass

ground:
  - {class: asphalt, shape: rectangle, center: [0, 25.5], size: [8, 81]}        # the road
  - {class: concrete, shape: rectangle, center: [-5.5, 25.5], size: [3, 81]}    # pavements
  - {class: concrete, shape: rectangle, center: [5.5, 25.5], size: [3, 81]}
  - {class: concrete, shape: rectangle, center: [0, 83], size: [28, 30]}        # courtyard
  - {class: concrete, shape: rectangle, center: [0, 66], size: [12, 8]}         # its entrance
  - {class: concrete, shape: rectangle, center: [18.5, 30], size: [23, 4]}      # the alley
  - {class: asphalt, shape: rectangle, center: [34, 59], size: [8, 78]}         # back lane
  - {class: concrete, shape: rectangle, center: [22, 82], size: [16, 4]}        # passage

obstacles:
  - {kind: building, center: [10, 104], size: [100, 12], height: 18, colour: grey}   # northernmost
  - {kind: building, center: [-27, 82], size: [26, 32], height: 12, colour: beige}
  - {kind: building, center: [22, 73], size: [16, 14], height: 10, colour: brown}
  - {kind: building, center: [22, 91], size: [16, 14], height: 10, colour: brown}
  - {kind: building, center: [-10, 66], size: [8, 8], height: 6, colour: beige}
  - {kind: building, center: [10, 66], size: [8, 8], height: 6, colour: beige}
  - {kind: building, center: [18.5, 14], size: [23, 28], height: 15, colour: grey}  # E1 | the alley
  - {kind: building, center: [18.5, 49], size: [23, 34], height: 15, colour: beige}  # E2 | between them
  - {kind: building, center: [49, 54], size: [22, 88], height: 20, colour: brown}
  - {kind: building, center: [-23.5, 15], size: [33, 30], height: 14, colour: grey}
  - {kind: building, center: [-23.5, 51], size: [33, 30], height: 14, colour: beige}
  # The blockage across the road and both pavements, building to building.
  - {kind: fence, points: [[-7.5, 60], [7.5, 60]], thickness: 0.15, height: 1.5, colour: orange}
  - {kind: car, center: [0, 58], size: [4.6, 1.9], yaw_deg: 0, colour: blue}
  - {kind: car, center: [-2.6, 20], size: [4.5, 1.8], yaw_deg: 90, colour: red}
  - {kind: car, center: [-2.6, 40], size: [4.5, 1.8], yaw_deg: 90, colour: white}

objects:
  - {name: garbage container, shape: box, position: [0, 86], size: [2.0, 1.2], height: 1.4, colour: dark_green}

mission:
  start: [0, 0]
  start_yaw_deg: 90
  goal_object: garbage container
  d_reach: 0.5
  time_limit: 900
