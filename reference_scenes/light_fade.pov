#version 3.7;
global_settings { assumed_gamma 1.0 }
// light_fade: fade_distance/fade_power: factor 2/(1+(d/fd)^fp) (section 5), a point light
// low over a long floor, and a second one with fade_power 1.
camera { location <0, 3, -6> look_at <0, 0, 2> right x*image_width/image_height }
light_source { <-1.5, 1, 0>, rgb <1, 0.8, 0.6> fade_distance 2 fade_power 2 }
light_source { <2, 0.5, 4>, rgb <0.4, 0.6, 1> fade_distance 1.5 fade_power 1 }
plane { y, -0.01 pigment { rgb 0.9 } finish { ambient 0 } }
sphere { <0, 0.5, 1.5>, 0.5 pigment { rgb 0.9 } finish { ambient 0 } }
