cam0:
  cam_overlaps: []
  camera_model: pinhole
  distortion_coeffs: [-0.28341218093726133, 0.09427001562372146, -0.0011044873519270117, 0.0007213941181004384]
  distortion_model: radtan
  intrinsics: [122.41873201045582, 121.90322014417853, 63.12490810936614, 64.71162551087432]
  resolution: [128, 128]
  rostopic: /dvs/image_reconstructed
