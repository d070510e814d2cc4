#version 3.7;
global_settings { assumed_gamma 1.0 }
// sphere_basic: one diffuse sphere, one point light, default finish.
camera { location <0, 0, -4> look_at <0, 0, 0> right x*image_width/image_height }
light_source { <3, 4, -5>, rgb 1 }
sphere { <0, 0, 0>, 1 pigment { rgb <0.8, 0.3, 0.2> } }
