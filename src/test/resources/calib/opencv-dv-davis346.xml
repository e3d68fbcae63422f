<?xml version="1.0"?>
<opencv_storage>
<DAVIS346_00000499>
  <camera_matrix type_id="opencv-matrix">
    <rows>3</rows>
    <cols>3</cols>
    <dt>d</dt>
    <data>
      3.2050000000000000e+02 0. 1.7120000000000000e+02 0.
      3.1980000000000001e+02 1.3190000000000001e+02 0. 0. 1.</data></camera_matrix>
  <distortion_coefficients type_id="opencv-matrix">
    <rows>1</rows>
    <cols>5</cols>
    <dt>d</dt>
    <data>
      -3.6199999999999999e-01 1.6100000000000000e-01 2.1000000000000001e-04
      -3.4000000000000002e-04 -3.1000000000000000e-02</data></distortion_coefficients>
  <image_width>346</image_width>
  <image_height>260</image_height>
  <type>camera</type>
  <use_fisheye_model>0</use_fisheye_model>
</DAVIS346_00000499>
<calibration_error>2.3144120000000001e-01</calibration_error>
<calibration_time>"Mon Dec 14 10:21:07 2026"</calibration_time>
</opencv_storage>
