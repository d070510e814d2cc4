#version 3.7;
global_settings { assumed_gamma 1.0 }
// light_spot: a spotlight with radius and falloff (smoothstep between them, section 5).
camera { location <0, 5, -6> look_at <0, 0, 0> right x*image_width/image_height }
light_source {
  <0, 6, 0>, rgb 1
  spotlight point_at <0.5, 0, 0.5> radius 15 falloff 25
}
plane { y, -0.01 pigment { rgb 0.9 } }
sphere { <0.5, 0.6, 0.5>, 0.6 pigment { rgb <0.9, 0.4, 0.4> } }
