#version 3.7;
global_settings { assumed_gamma 1.0 }
// xform_matrix: matrix < 12 values > (row-vector convention p' = p*M, section 9): a shear,
// a rotation written as a matrix, and a matrix combined with other transforms.
camera { location <0, 3, -6> look_at <0, 0.8, 0> right x*image_width/image_height }
light_source { <-4, 6, -5>, rgb 1 }
light_source { <4, 3, -4>, rgb 0.3 }
plane { y, -0.01 pigment { checker rgb 0.8 rgb 0.5 } }
box { <-0.5, 0, -0.5>, <0.5, 1.2, 0.5>
  matrix < 1, 0, 0,
           0.6, 1, 0,
           0, 0, 1,
           -2, 0, 0 >
  pigment { rgb <0.9, 0.3, 0.2> } finish { phong 0.5 } }
sphere { 0, 0.7
  matrix < 1, 0.3, 0,  0, 0.8, 0.2,  0.4, 0, 1.1,  0, 1, 0 >
  pigment { rgb <0.3, 0.8, 0.3> } finish { phong 0.8 } }
cylinder { 0, y*1.2, 0.4
  matrix < 0.866, 0, -0.5,  0, 1, 0,  0.5, 0, 0.866,  0, 0, 0 >
  scale <1, 1, 0.5> rotate x*-20 translate <2, 0.2, 0>
  pigment { rgb <0.3, 0.4, 0.9> } finish { specular 0.5 } }
