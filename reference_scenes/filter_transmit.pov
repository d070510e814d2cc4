#version 3.7;
global_settings { assumed_gamma 1.0 }
// filter_transmit: rgbf (tinted) and rgbt (untinted) spheres and an rgbft box, ior 1, over a
// checker; ambient/diffuse scaled by att = 1-f-t, highlights not (sections 2.1, 3).
camera { location <0, 2, -6> look_at <0, 0.8, 0> right x*image_width/image_height }
background { rgb <0.6, 0.7, 0.9> }
light_source { <-3, 7, -6>, rgb 1 }
plane { y, -0.01 pigment { checker rgb 0.9 rgb 0.15 scale 0.6 } }
sphere { <-2, 0.9, 0>, 0.9 pigment { rgbf <1, 0.3, 0.2, 0.8> } finish { phong 0.8 } }
sphere { <0, 0.9, 0>, 0.9 pigment { rgbt <0.2, 0.4, 1, 0.7> } finish { phong 0.8 } }
box { <1.2, 0, -0.8>, <2.8, 1.6, 0.8> pigment { rgbft <0.3, 1, 0.3, 0.4, 0.3> } finish { specular 0.6 } }
