#version 3.7;
global_settings { assumed_gamma 1.0 }
// light_behind: a light under the floor plane and one inside a closed box: a surface whose
// lit side faces away from the viewer gets no diffuse or highlight, only ambient
// (N.L < 1e-10 skips the light, section 2.1).
camera { location <0, 3, -5> look_at <0, 0.5, 0> right x*image_width/image_height }
light_source { <0, -2, 0>, rgb 1 }
light_source { <2, 0.5, 0>, rgb <1, 0.5, 0.2> }
light_source { <-4, 5, -6>, rgb 0.4 }
plane { y, -0.01 pigment { checker rgb 0.8 rgb 0.4 } finish { phong 0.5 } }
box { <1.5, 0.01, -0.5>, <2.5, 1, 0.5> pigment { rgb <0.4, 0.8, 0.4> } finish { phong 0.9 } }
sphere { <-1, 0.8, 0>, 0.8 pigment { rgb <0.9, 0.4, 0.4> } finish { phong 0.9 } }
