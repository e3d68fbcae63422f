image_width: 346
image_height: 260
camera_name: davis346_00000499
camera_matrix:
  rows: 3
  cols: 3
  data: [320.5, 0, 171.2, 0, 319.8, 131.9, 0, 0, 1]
distortion_model: plumb_bob
distortion_coefficients:
  rows: 1
  cols: 5
  data: [-0.362, 0.161, 0.00021, -0.00034, -0.031]
rectification_matrix:
  rows: 3
  cols: 3
  data: [1, 0, 0, 0, 1, 0, 0, 0, 1]
projection_matrix:
  rows: 3
  cols: 4
  data: [301.2215, 0, 170.8812, 0, 0, 305.6331, 131.0147, 0, 0, 0, 1, 0]
