#version 3.7;
global_settings { assumed_gamma 1.0 }
// prim_triangle: flat triangles, both windings and both sides lit (normal flipped toward
// the viewer, section 9), sharing edges (edge points count as hits).
camera { location <0, 2, -5> look_at <0, 0.8, 0> right x*image_width/image_height }
light_source { <-3, 6, -5>, rgb 1 }
light_source { <3, 2, 3>, rgb <0.3, 0.3, 0.5> }
plane { y, -0.01 pigment { rgb 0.6 } }
triangle { <-2.5, 0, 0>, <-1, 0, 0.5>, <-1.8, 2, 0> pigment { rgb <0.9, 0.3, 0.2> } }
triangle { <-0.8, 0.2, 0>, <0.8, 0.2, 0>, <0, 1.8, 0.6> pigment { rgb <0.2, 0.8, 0.3> } finish { phong 0.7 } }
triangle { <0.8, 0.2, 0>, <0, 1.8, 0.6>, <1.2, 1.6, -0.4> pigment { rgb <0.2, 0.3, 0.9> } finish { phong 0.7 } }
triangle { <1.5, 0, -0.5>, <2.6, 1.8, 0.5>, <2.8, 0, 0.2> pigment { rgb <0.9, 0.9, 0.3> } }
