image_width: 346
image_height: 260
camera_name: dvxplorer_mini
camera_matrix:
  rows: 3
  cols: 3
  data: [180.3, 0.0, 170.4, 0.0, 180.1, 128.8, 0.0, 0.0, 1.0]
distortion_model: equidistant
distortion_coefficients:
  rows: 1
  cols: 4
  data: [-0.021, 0.012, -0.0052, 0.0011]
rectification_matrix:
  rows: 3
  cols: 3
  data: [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
projection_matrix:
  rows: 3
  cols: 4
  data: [180.3, 0.0, 170.4, 0.0, 0.0, 180.1, 128.8, 0.0, 0.0, 0.0, 1.0, 0.0]
