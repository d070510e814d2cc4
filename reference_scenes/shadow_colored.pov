#version 3.7;
global_settings { assumed_gamma 1.0 }
// shadow_colored: coloured shadows: shadow rays multiply by C*f+t at every crossed
// surface, so a closed filter object tints by (C*f+t)^2 (section 6.1).
camera { location <0, 5, -5> look_at <0, 0.3, 0.5> right x*image_width/image_height }
light_source { <0, 6, 1>, rgb 1 }
plane { y, -0.01 pigment { rgb 0.9 } }
sphere { <-1.6, 1.2, 0.5>, 0.6 pigment { rgbf <1, 0.2, 0.2, 0.9> } }
box { <-0.5, 1, 0>, <0.5, 1.3, 1> pigment { rgbf <0.2, 1, 0.3, 0.7> } }
sphere { <1.6, 1.2, 0.5>, 0.6 pigment { rgbt <0.2, 0.2, 1, 0.6> } }
disc { <0, 2.2, 2>, y, 0.6 pigment { rgbft <1, 1, 0, 0.5, 0.3> } }
