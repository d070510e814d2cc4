#version 3.7;
global_settings { assumed_gamma 1.0 }
// light_spot_tightness: tightness 20 (ct^tightness) on top of radius/falloff (section 5),
// with an off-axis spotlight hitting a wall and a floor.
camera { location <0, 2, -6> look_at <0, 1.2, 0> right x*image_width/image_height }
light_source {
  <-3, 4, -3>, rgb <1, 0.9, 0.7>
  spotlight point_at <0.5, 0.5, 1.5> radius 20 falloff 40 tightness 20
}
light_source { <2, 3, -8>, rgb 0.1 shadowless }
plane { y, -0.01 pigment { rgb 0.8 } }
plane { -z, -2.01 pigment { rgb <0.7, 0.8, 0.9> } }
box { <0, 0, 0.5>, <1, 1, 1.5> rotate y*20 pigment { rgb <0.9, 0.8, 0.3> } }
