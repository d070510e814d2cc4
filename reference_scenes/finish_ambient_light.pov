#version 3.7;
global_settings { assumed_gamma 1.0 ambient_light rgb <0.5, 1.5, 0.8> }
// finish_ambient_light: global ambient_light is a per-channel rgb multiplier of ambient
// (section 2.1, 7) but not of emission.
camera { location <0, 0.6, -4> look_at <0, 0, 0> right x*image_width/image_height }
light_source { <-3, 4, -4>, rgb 0.7 }
sphere { <-1.1, 0, 0>, 0.9 pigment { rgb <0.8, 0.4, 0.5> } finish { ambient 0.5 diffuse 0.3 } }
sphere { <1.1, 0, 0>, 0.9 pigment { rgb <0.8, 0.4, 0.5> } finish { ambient 0 emission 0.5 diffuse 0.3 } }
plane { y, -0.9 pigment { rgb 0.5 } }
