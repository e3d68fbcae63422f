%YAML:1.0
---
calibration_time: "Mon 14 Dec 2026 10:21:07 UTC"
nr_of_frames: 31
image_width: 346
image_height: 260
board_width: 9
board_height: 6
square_size: 2.5000000000000001e-02
flags: 0
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 3.2050000000000000e+02, 0., 1.7120000000000000e+02, 0.,
       3.1980000000000001e+02, 1.3190000000000001e+02, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 5
   cols: 1
   dt: d
   data: [ -3.6199999999999999e-01, 1.6100000000000000e-01,
       2.1000000000000001e-04, -3.4000000000000002e-04,
       -3.1000000000000000e-02 ]
avg_reprojection_error: 2.3144120000000001e-01
