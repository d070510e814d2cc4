#version 3.7;
global_settings { assumed_gamma 1.0 }
// prim_box: boxes with unsorted corners (sorted per axis, section 9), rotated and scaled.
camera { location <1, 3, -6> look_at <0, 0.6, 0> right x*image_width/image_height }
light_source { <-4, 6, -5>, rgb 1 }
light_source { <5, 3, -2>, rgb 0.3 }
plane { y, -0.01 pigment { rgb 0.7 } }
box { <1, 1, 1>, <-1, 0, -1> translate <-2, 0, 0> pigment { rgb <0.9, 0.3, 0.2> } finish { phong 0.5 } }
box { <-0.6, -0.6, -0.6>, <0.6, 0.6, 0.6> rotate <30, 40, 10> translate <0.3, 1, 0> pigment { rgb <0.2, 0.7, 0.9> } finish { specular 0.5 } }
box { <0, 0, 0>, <1, 1, 1> scale <0.5, 2, 1> rotate y*-20 translate <2, 0, 0> pigment { rgb <0.8, 0.8, 0.2> } }
