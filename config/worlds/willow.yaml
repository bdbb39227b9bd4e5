# Willow world: 58 m x 45 m office building at the scale of the Willow Garage
# world used by PETLON and the paper. A 4 m main corridor runs east-west; two
# bands of offices open onto it, each office split by an inner wall with a
# doorway; nine object locations o1-o9 sit in offices, and a person to deliver
# to in the north-east. Single source of truth for maps/willow.{yaml,pgm}.
# Units: metres and radians (REP-103).
name: willow
map:
  width: 58.0
  height: 45.0
  resolution: 0.05
  yaml: ../../maps/willow.yaml
robot:
  radius: 0.18
  start: [3.0, 22.0, 0.0]        # west end of the main corridor
  start_covariance: [0.02, 0.02, 0.005]
parameters:
  eta: 3.0
walls:
  thickness: 0.15
  segments:
    - [0, 20, 4.175, 20]
    - [5.825, 20, 14.175, 20]
    - [15.825, 20, 23.675, 20]
    - [25.325, 20, 32.675, 20]
    - [34.325, 20, 42.175, 20]
    - [43.825, 20, 52.175, 20]
    - [53.825, 20, 58, 20]
    - [0, 24, 4.175, 24]
    - [5.825, 24, 14.175, 24]
    - [15.825, 24, 23.675, 24]
    - [25.325, 24, 32.675, 24]
    - [34.325, 24, 42.175, 24]
    - [43.825, 24, 52.175, 24]
    - [53.825, 24, 58, 24]
    - [10, 0, 10, 20]
    - [10, 24, 10, 45]
    - [20, 0, 20, 20]
    - [20, 24, 20, 45]
    - [29, 0, 29, 20]
    - [29, 24, 29, 45]
    - [38, 0, 38, 20]
    - [38, 24, 38, 45]
    - [48, 0, 48, 20]
    - [48, 24, 48, 45]
    - [0, 10, 6.925, 10]
    - [8.575, 10, 10, 10]
    - [0, 34.5, 6.925, 34.5]
    - [8.575, 34.5, 10, 34.5]
    - [10, 10, 16.925, 10]
    - [18.575, 10, 20, 10]
    - [10, 34.5, 16.925, 34.5]
    - [18.575, 34.5, 20, 34.5]
    - [20, 10, 25.925, 10]
    - [27.575, 10, 29, 10]
    - [20, 34.5, 25.925, 34.5]
    - [27.575, 34.5, 29, 34.5]
    - [29, 10, 34.925, 10]
    - [36.575, 10, 38, 10]
    - [29, 34.5, 34.925, 34.5]
    - [36.575, 34.5, 38, 34.5]
    - [38, 10, 44.925, 10]
    - [46.575, 10, 48, 10]
    - [38, 34.5, 44.925, 34.5]
    - [46.575, 34.5, 48, 34.5]
    - [48, 10, 54.925, 10]
    - [56.575, 10, 58, 10]
    - [48, 34.5, 54.925, 34.5]
    - [56.575, 34.5, 58, 34.5]
  boxes:   # desks and cabinets
    - [2, 3, 5, 4.5]
    - [2, 14, 5, 15.5]
    - [2, 28.5, 5, 30]
    - [2, 39.5, 5, 41]
    - [12, 3, 15, 4.5]
    - [12, 14, 15, 15.5]
    - [12, 28.5, 15, 30]
    - [12, 39.5, 15, 41]
    - [22, 3, 25, 4.5]
    - [22, 14, 25, 15.5]
    - [22, 28.5, 25, 30]
    - [22, 39.5, 25, 41]
    - [31, 3, 34, 4.5]
    - [31, 14, 34, 15.5]
    - [31, 28.5, 34, 30]
    - [31, 39.5, 34, 41]
    - [40, 3, 43, 4.5]
    - [40, 14, 43, 15.5]
    - [40, 28.5, 43, 30]
    - [40, 39.5, 43, 41]
    - [50, 3, 53, 4.5]
    - [50, 14, 53, 15.5]
    - [50, 28.5, 53, 30]
    - [50, 39.5, 53, 41]
regions:
  - {name: start, kind: start, box: [1, 20.6, 5, 23.4]}
  - {name: o1, kind: object, box: [4, 16, 6, 18]}
  - {name: o2, kind: object, box: [14, 5.5, 16, 7.5]}
  - {name: o3, kind: object, box: [23.5, 26, 25.5, 28]}
  - {name: o4, kind: object, box: [32.5, 16, 34.5, 18]}
  - {name: o5, kind: object, box: [32.5, 37, 34.5, 39]}
  - {name: o6, kind: object, box: [42, 5.5, 44, 7.5]}
  - {name: o7, kind: object, box: [42, 26, 44, 28]}
  - {name: o8, kind: object, box: [52, 16, 54, 18]}
  - {name: o9, kind: object, box: [14, 37, 16, 39]}
  - {name: person, kind: person, box: [51, 35.5, 55, 38.5]}
landmarks:
  - {id: corr_s0, kind: poster, x: 7, y: 20.08, z: 0.4, yaw: 1.570796, tag_id: 40, tag_size: 0.2}
  - {id: corr_s1, kind: poster, x: 17, y: 20.08, z: 0.4, yaw: 1.570796, tag_id: 41, tag_size: 0.2}
  - {id: corr_s2, kind: poster, x: 26.5, y: 20.08, z: 0.4, yaw: 1.570796, tag_id: 42, tag_size: 0.2}
  - {id: corr_s3, kind: poster, x: 35.5, y: 20.08, z: 0.4, yaw: 1.570796, tag_id: 43, tag_size: 0.2}
  - {id: corr_s4, kind: poster, x: 45, y: 20.08, z: 0.4, yaw: 1.570796, tag_id: 44, tag_size: 0.2}
  - {id: corr_s5, kind: poster, x: 55, y: 20.08, z: 0.4, yaw: 1.570796, tag_id: 45, tag_size: 0.2}
  - {id: corr_n0, kind: poster, x: 10.5, y: 23.92, z: 0.4, yaw: -1.570796, tag_id: 46, tag_size: 0.2}
  - {id: corr_n1, kind: poster, x: 19.5, y: 23.92, z: 0.4, yaw: -1.570796, tag_id: 47, tag_size: 0.2}
  - {id: corr_n2, kind: poster, x: 29, y: 23.92, z: 0.4, yaw: -1.570796, tag_id: 48, tag_size: 0.2}
  - {id: corr_n3, kind: poster, x: 38.5, y: 23.92, z: 0.4, yaw: -1.570796, tag_id: 49, tag_size: 0.2}
  - {id: corr_n4, kind: poster, x: 48, y: 23.92, z: 0.4, yaw: -1.570796, tag_id: 50, tag_size: 0.2}
  - {id: office_0, kind: book_shelf, x: 0.08, y: 15, z: 0.4, yaw: 0, tag_id: 51, tag_size: 0.2}
  - {id: office_1, kind: book_shelf, x: 0.08, y: 30, z: 0.4, yaw: 0, tag_id: 52, tag_size: 0.2}
  - {id: office_2, kind: book_shelf, x: 57.92, y: 15, z: 0.4, yaw: 3.141593, tag_id: 53, tag_size: 0.2}
  - {id: office_3, kind: book_shelf, x: 57.92, y: 38, z: 0.4, yaw: 3.141593, tag_id: 54, tag_size: 0.2}
  - {id: office_4, kind: book_shelf, x: 29.08, y: 5, z: 0.4, yaw: 0, tag_id: 55, tag_size: 0.2}
  - {id: office_5, kind: book_shelf, x: 29.08, y: 40, z: 0.4, yaw: 0, tag_id: 56, tag_size: 0.2}
doors:   # open 1.5 m doorways
  - {name: w1, center: [5, 20], yaw: 1.570796, width: 1.5, opening: open}
  - {name: w2, center: [5, 24], yaw: -1.570796, width: 1.5, opening: open}
  - {name: w3, center: [7.75, 10], yaw: 1.570796, width: 1.5, opening: open}
  - {name: w4, center: [7.75, 34.5], yaw: -1.570796, width: 1.5, opening: open}
  - {name: w5, center: [15, 20], yaw: 1.570796, width: 1.5, opening: open}
  - {name: w6, center: [15, 24], yaw: -1.570796, width: 1.5, opening: open}
  - {name: w7, center: [17.75, 10], yaw: 1.570796, width: 1.5, opening: open}
  - {name: w8, center: [17.75, 34.5], yaw: -1.570796, width: 1.5, opening: open}
  - {name: w9, center: [24.5, 20], yaw: 1.570796, width: 1.5, opening: open}
  - {name: w10, center: [24.5, 24], yaw: -1.570796, width: 1.5, opening: open}
  - {name: w11, center: [26.75, 10], yaw: 1.570796, width: 1.5, opening: open}
  - {name: w12, center: [26.75, 34.5], yaw: -1.570796, width: 1.5, opening: open}
  - {name: w13, center: [33.5, 20], yaw: 1.570796, width: 1.5, opening: open}
  - {name: w14, center: [33.5, 24], yaw: -1.570796, width: 1.5, opening: open}
  - {name: w15, center: [35.75, 10], yaw: 1.570796, width: 1.5, opening: open}
  - {name: w16, center: [35.75, 34.5], yaw: -1.570796, width: 1.5, opening: open}
  - {name: w17, center: [43, 20], yaw: 1.570796, width: 1.5, opening: open}
  - {name: w18, center: [43, 24], yaw: -1.570796, width: 1.5, opening: open}
  - {name: w19, center: [45.75, 10], yaw: 1.570796, width: 1.5, opening: open}
  - {name: w20, center: [45.75, 34.5], yaw: -1.570796, width: 1.5, opening: open}
  - {name: w21, center: [53, 20], yaw: 1.570796, width: 1.5, opening: open}
  - {name: w22, center: [53, 24], yaw: -1.570796, width: 1.5, opening: open}
  - {name: w23, center: [55.75, 10], yaw: 1.570796, width: 1.5, opening: open}
  - {name: w24, center: [55.75, 34.5], yaw: -1.570796, width: 1.5, opening: open}
dynamic_obstacles:
  - {name: bot1, radius: 0.18, speed: 0.3, path: [[6, 22], [52, 22]]}
