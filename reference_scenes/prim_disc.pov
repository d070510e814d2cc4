#version 3.7;
global_settings { assumed_gamma 1.0 }
// prim_disc: discs with and without a hole, tilted, and seen from both sides (the normal
// flips toward the viewer, section 2.0).
camera { location <0, 2.5, -5> look_at <0, 0.8, 0> right x*image_width/image_height }
light_source { <-3, 6, -5>, rgb 1 }
plane { y, -0.01 pigment { checker rgb 0.8 rgb 0.4 } }
disc { <-1.8, 1, 0>, <0, 0.3, -1>, 0.9 pigment { rgb <0.9, 0.4, 0.2> } finish { phong 0.5 } }
disc { <0.3, 1.1, 0.5>, <1, 1, -1>, 1, 0.4 pigment { rgb <0.3, 0.8, 0.9> } }
disc { <2, 0.9, 0>, <-1, 0, -1>, 0.7 pigment { rgb <0.8, 0.8, 0.2> } }
