#version 3.7;
global_settings { assumed_gamma 1.0 }
// light_parallel: a parallel light; the shadow ray length is the distance to the plane
// through the light position, so the sphere above that plane casts no shadow (section 5).
camera { location <0, 4, -7> look_at <0, 0.5, 0> right x*image_width/image_height }
light_source { <0, 3, 0>, rgb 1 parallel point_at <1, 0, 1> }
plane { y, -0.01 pigment { rgb <0.9, 0.9, 0.8> } }
box { <-2.5, 0, -0.5>, <-1.5, 1, 0.5> pigment { rgb <0.8, 0.3, 0.3> } }
sphere { <0.5, 0.7, 0>, 0.7 pigment { rgb <0.3, 0.8, 0.3> } }
sphere { <-2.5, 4, -3>, 0.6 pigment { rgb <0.3, 0.3, 0.9> } }
