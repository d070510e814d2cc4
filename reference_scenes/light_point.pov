#version 3.7;
global_settings { assumed_gamma 1.0 }
// light_point: two coloured point lights with shadows; no distance falloff (section 5).
camera { location <0, 2.5, -6> look_at <0, 0.6, 0> right x*image_width/image_height }
light_source { <-4, 5, -3>, rgb <1, 0.6, 0.3> }
light_source { <3, 3, -4>, rgb <0.2, 0.4, 0.9> }
plane { y, -0.01 pigment { rgb 0.8 } }
sphere { <0, 1, 0>, 1 pigment { rgb 0.9 } }
