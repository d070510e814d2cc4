#version 3.7;
global_settings { assumed_gamma 1.0 }
// prim_cone: closed and open cones, a frustum, a point cone and an equal-radius cone that
// becomes a cylinder (section 9, [S]).
camera { location <0, 3, -6.5> look_at <0, 0.7, 0> right x*image_width/image_height }
light_source { <-4, 6, -5>, rgb 1 }
light_source { <4, 2, -4>, rgb 0.3 }
plane { y, -0.01 pigment { rgb 0.75 } }
cone { <-2.4, 0, 0>, 0.7, <-2.4, 1.6, 0>, 0 pigment { rgb <0.9, 0.3, 0.2> } finish { phong 0.6 } }
cone { <-0.8, 0, 0>, 0.6, <-0.8, 1.4, 0>, 0.25 pigment { rgb <0.9, 0.8, 0.2> } }
cone { <0.8, 1.5, 0>, 0.7, <0.8, 0.2, -0.3>, 0.2 open pigment { rgb <0.3, 0.8, 0.3> } }
cone { <2.4, 0, 0>, 0.4, <2.4, 1.2, 0>, 0.4 pigment { rgb <0.3, 0.4, 0.9> } finish { specular 0.6 } }
