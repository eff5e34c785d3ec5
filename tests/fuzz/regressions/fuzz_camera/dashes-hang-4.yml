%YAML:1.ÿÿÿÿÿ˜˜˜˜˜˜˜˜˜˜˜˜˜˜ÿÿÿÿÿÿÿÿÿft04.jqg
  - lef~0
---- !-OOOpg
  - lef~0
---- !!op#encv-ma   5.3591573396163199e+02, 2.3557082909788173e+02, 0., 0., 1. ]
distortion_coeš icients: !!opencv-matrix
   rows: 5
   cols: 1
   dt: d
   datatrÿÿÿÿÿÿÿÿÿv-matrÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿ˜˜˜˜˜˜˜˜˜˜˜˜˜˜ÿÿÿÿÿÿÿÿÿfut04.jqg
  - lef~0
---- !-OOOpg
  - lef~0
---- !!op#encv-matrÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿ !!op#encv-matrÿÿÿÿÿÿÿÿÿÿ: [ -2.6637260909660682e-01, -3.0
---
nframes: 13
camera_matrix: @!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 5.3591573396163199e+02, 0., 3.4228315473308373e+02, 0.,
    %OOOpg
  - datalef~0
-OOOpg
  - lef~0
---- !!op#encv-matrÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿimÿÿÿÿÿÿÿÿÿÿ˜˜˜˜˜˜˜˜˜˜˜˜˜˜ÿÿÿÿÿÿÿÿÿft04.--- !!op#encv-matrÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿ˜˜˜˜˜˜˜˜˜˜˜˜˜˜ÿÿÿÿÿÿÿÿÿft04.jqg
  - lef~0
---- !-OOOpg
  - lef~0
----
-OOOpg
  - lef~0
---- !!op#eencv-matrÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿ˜˜˜˜˜˜˜˜˜˜˜˜˜˜ÿÿÿÿÿÿÿÿÿft04.jqg
  - lef~0
---- !-OOOpg
  - lef~0
---- !!op#encv-ma   5.3591573396163199e+02, 2.3557082909788173e+02, 0., 0., 1. ]
distortion_coeš icients: !!opencv-matrix
   rows: 5
   cols: 1
   dt: d
   datatrÿÿÿÿÿÿÿÿÿv-matrÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿ˜˜˜˜˜˜˜˜˜˜˜˜˜˜ÿÿÿÿÿÿÿÿÿfut04.jqg
  - lef~0
---- !-OOOpg
  - lef~0
---- !!op#encv-matrÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿ !!op#encv-matrÿÿÿÿÿÿÿÿÿÿ: [ -2.6637260909660682e-01, -3.8588898922304653e-02,
       1.7831947042852964e-03, -2.8122100441115472e-04,
       2.3839153080878486e-01 ]
avg_reprojection_error: 3.9259098975581364e-01
per_view_reprojection_errors: !!opencv-matrix
   rows: 13
   cols: 1
   dt: f
   data: [ 1.92965463e-01, 1.18204820e+00, 1.73180386e-01,
       1.93417311e-01, 1.59574091e-01,ÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿ˜˜˜˜˜˜˜˜˜˜ 1.79683909e-01, 2.30989486e-01,
       2.36˜˜˜˜ÿÿÿÿÿÿÿft04.jqg
  - l66ÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿ˜˜˜˜˜˜˜˜˜˜˜˜˜˜ÿÿÿÿÿÿÿft04.jqg
  - lef~0
---- !!opencv-matrix!op-]01 ]

