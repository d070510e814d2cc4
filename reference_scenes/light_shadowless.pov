#version 3.7;
global_settings { assumed_gamma 1.0 }
// light_shadowless: a shadowless light gives diffuse but no shadow and no phong/specular;
// the other light gives both (section 5), plus an object with no_shadow.
camera { location <0, 3, -6> look_at <0, 0.6, 0> right x*image_width/image_height }
light_source { <-4, 5, -3>, rgb <0.7, 0.7, 1> shadowless }
light_source { <4, 5, -3>, rgb <1, 0.8, 0.5> }
plane { y, -0.01 pigment { rgb 0.8 } }
sphere { <-1.1, 1, 0>, 1 pigment { rgb <0.9, 0.3, 0.3> } finish { phong 0.8 specular 0.5 } }
sphere { <1.3, 0.7, 0>, 0.7 pigment { rgb <0.3, 0.9, 0.3> } finish { phong 0.8 } no_shadow }
