#version 3.7;
global_settings { assumed_gamma 1.0 }
// prim_cylinder: closed cylinders (end caps with +-axis normals), an open one seen from
// inside, and a tilted one (section 9).
camera { location <0, 3, -6> look_at <0, 0.6, 0> right x*image_width/image_height }
light_source { <-4, 6, -5>, rgb 1 }
light_source { <4, 2, -4>, rgb 0.3 }
plane { y, -0.01 pigment { rgb 0.75 } }
cylinder { <-2.2, 0, 0>, <-2.2, 1.5, 0>, 0.6 pigment { rgb <0.9, 0.3, 0.2> } finish { phong 0.6 } }
cylinder { <0, 0.2, -0.5>, <0, 1.4, 0.8>, 0.6 open pigment { rgb <0.3, 0.8, 0.3> } }
cylinder { <1.2, 0.5, -1>, <2.8, 1.2, 0.5>, 0.35 pigment { rgb <0.3, 0.4, 0.9> } finish { specular 0.6 } }
