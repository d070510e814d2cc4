#version 3.7;
global_settings { assumed_gamma 1.0 }
// lang_includes: POV-Ray's own colors.inc, finish.inc and metals.inc (found on the
// include path), named colours, colour arithmetic and member access.
#include "colors.inc"
#include "finish.inc"
#include "metals.inc"
camera { location <0, 2, -5.5> look_at <0, 0.8, 0> right x*image_width/image_height }
background { color MidnightBlue }
light_source { <-4, 6, -5>, color White }
light_source { <4, 3, -4>, color White*0.3 }
plane { y, -0.01 pigment { checker color Wheat color Gray30 } }
sphere { <-2, 0.8, 0>, 0.8 texture { T_Brass_1B } }
sphere { <0, 0.8, 0>, 0.8 pigment { color red 0.8 green 0.5 blue 0.2 } finish { Phong_Glossy } }
#declare C = rgb <0.2, 0.6, 0.9>;
sphere { <2, 0.8, 0>, 0.8 pigment { color rgb <C.blue, C.green, C.red> * 0.9 } finish { Shiny } }
