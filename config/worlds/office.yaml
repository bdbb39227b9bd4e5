# Office world (paper, Office Domain): 36 m x 25 m, start area S, nine cubicles
# c1-c9 with 2 m doorways, a lift L, and AprilTag landmarks on objects outside the
# cubicles. A central block of meeting rooms (the island) splits the open area
# into a north corridor with almost no landmarks and a south corridor lined with
# them, so the shortest route between two places is not always the one richest
# in information. This file is the single source of truth: maps/office.{yaml,pgm}
# are generated from it by `mptp_make_map` (see README), never edited by hand.
# Units: metres and radians (REP-103); x east, y north, origin at the map corner.
name: office
map:
  width: 36.0
  height: 25.0
  resolution: 0.05
  yaml: ../../maps/office.yaml   # generated; relative to this file
robot:
  radius: 0.18                   # TurtleBot 2 footprint radius [m]
  start: [2.0, 12.5, 0.0]        # x [m], y [m], theta [rad], inside S
  start_covariance: [0.02, 0.02, 0.005]   # variances [m^2, m^2, rad^2] (diagonal)
parameters:
  eta: 3.0                       # uncertainty budget on tr(Sigma) at the goal node [m^2] (paper)
walls:
  thickness: 0.15
  segments:
    - [4, 19.5, 5.925, 19.5]
    - [8.075, 19.5, 11.925, 19.5]
    - [14.075, 19.5, 17.925, 19.5]
    - [20.075, 19.5, 23.925, 19.5]
    - [26.075, 19.5, 29.925, 19.5]
    - [32.075, 19.5, 34, 19.5]
    - [4, 19.5, 4, 25]
    - [10, 19.5, 10, 25]
    - [16, 19.5, 16, 25]
    - [22, 19.5, 22, 25]
    - [28, 19.5, 28, 25]
    - [34, 19.5, 34, 25]
    - [6, 5.5, 7.925, 5.5]
    - [10.075, 5.5, 13.925, 5.5]
    - [16.075, 5.5, 19.925, 5.5]
    - [22.075, 5.5, 25.925, 5.5]
    - [28.075, 5.5, 30, 5.5]
    - [6, 0, 6, 5.5]
    - [12, 0, 12, 5.5]
    - [18, 0, 18, 5.5]
    - [24, 0, 24, 5.5]
    - [30, 0, 30, 5.5]
    - [33.3, 10.3, 33.3, 11.425]
    - [33.3, 13.575, 33.3, 14.7]
    - [33.3, 10.3, 36, 10.3]
    - [33.3, 14.7, 36, 14.7]
  boxes:
    - [8, 10.5, 28, 14.5]   # the island: meeting rooms, solid for the robot
regions:
  - {name: s, kind: start, box: [0.6, 10.5, 3.4, 14.5]}
  - {name: c1, kind: cubicle, box: [4.4, 19.9, 9.6, 24.6]}
  - {name: c2, kind: cubicle, box: [10.4, 19.9, 15.6, 24.6]}
  - {name: c3, kind: cubicle, box: [16.4, 19.9, 21.6, 24.6]}
  - {name: c4, kind: cubicle, box: [22.4, 19.9, 27.6, 24.6]}
  - {name: c5, kind: cubicle, box: [28.4, 19.9, 33.6, 24.6]}
  - {name: c6, kind: cubicle, box: [6.4, 0.4, 11.6, 5.1]}
  - {name: c7, kind: cubicle, box: [12.4, 0.4, 17.6, 5.1]}
  - {name: c8, kind: cubicle, box: [18.4, 0.4, 23.6, 5.1]}
  - {name: c9, kind: cubicle, box: [24.4, 0.4, 29.6, 5.1]}
  - {name: l, kind: lift, box: [33.7, 10.7, 35.6, 14.3]}
landmarks:   # tag_size is the edge of the tag's black square [m]; z its centre's height
  - {id: printer, kind: printer, x: 11, y: 10.42, z: 0.4, yaw: -1.570796, tag_id: 0, tag_size: 0.2}
  - {id: vending_machine, kind: vending_machine, x: 18, y: 10.42, z: 0.4, yaw: -1.570796, tag_id: 1, tag_size: 0.2}
  - {id: book_shelf, kind: book_shelf, x: 25, y: 10.42, z: 0.4, yaw: -1.570796, tag_id: 2, tag_size: 0.2}
  - {id: trash_can, kind: trash_can, x: 23.2, y: 6.2, z: 0.4, yaw: 1.570796, tag_id: 3, tag_size: 0.2, footprint: [0.5, 0.6]}
  - {id: lounge, kind: lounge, x: 3, y: 7.3, z: 0.4, yaw: 1.570796, tag_id: 4, tag_size: 0.2, footprint: [1.6, 0.8]}
  - {id: water_cooler, kind: water_cooler, x: 31.4, y: 8.5, z: 0.4, yaw: 3.141593, tag_id: 5, tag_size: 0.2, footprint: [0.5, 0.5]}
  - {id: notice_board, kind: notice_board, x: 7.92, y: 12.5, z: 0.4, yaw: 3.141593, tag_id: 6, tag_size: 0.2}
  - {id: coffee_machine, kind: coffee_machine, x: 28.08, y: 12.5, z: 0.4, yaw: 0, tag_id: 7, tag_size: 0.2}
doors:   # the cubicles' and the lift's 2 m doorways have no door leaf
  - {name: c1_door, from: c1, center: [7, 19.5], yaw: -1.570796, width: 2, opening: open}
  - {name: c2_door, from: c2, center: [13, 19.5], yaw: -1.570796, width: 2, opening: open}
  - {name: c3_door, from: c3, center: [19, 19.5], yaw: -1.570796, width: 2, opening: open}
  - {name: c4_door, from: c4, center: [25, 19.5], yaw: -1.570796, width: 2, opening: open}
  - {name: c5_door, from: c5, center: [31, 19.5], yaw: -1.570796, width: 2, opening: open}
  - {name: c6_door, from: c6, center: [9, 5.5], yaw: 1.570796, width: 2, opening: open}
  - {name: c7_door, from: c7, center: [15, 5.5], yaw: 1.570796, width: 2, opening: open}
  - {name: c8_door, from: c8, center: [21, 5.5], yaw: 1.570796, width: 2, opening: open}
  - {name: c9_door, from: c9, center: [27, 5.5], yaw: 1.570796, width: 2, opening: open}
  - {name: l_door, from: l, center: [33.3, 12.5], yaw: 3.141593, width: 2, opening: open}
dynamic_obstacles:   # other robots looping in the corridors (used by the simulator)
  - {name: bot1, radius: 0.18, speed: 0.25, path: [[9, 8], [27, 8]]}
  - {name: bot2, radius: 0.18, speed: 0.20, path: [[30, 17], [6, 17]]}
