#version 3.7;
global_settings { assumed_gamma 1.0 }
// checker_xform: checker pigments with pigment and texture transforms (scale, rotate,
// translate) on a plane, a box and a sphere; the checker is a 3D pattern.
camera { location <0, 3, -6> look_at <0, 0.5, 0> right x*image_width/image_height }
light_source { <-4, 6, -5>, rgb 1 }
plane { y, -0.01 texture { pigment { checker rgb <0.9, 0.9, 0.8> rgb <0.2, 0.2, 0.3> scale 0.7 rotate y*30 } } }
box { <-2.62, 0, -0.6>, <-1.2, 1.4, 0.8> pigment { checker rgb <1, 0.3, 0.2> rgb <0.2, 0.2, 1> scale 0.35 translate <0.1, 0.05, 0> } }
sphere { <0.2, 1, 0>, 1 texture { pigment { checker rgb 1 rgb <0.1, 0.6, 0.2> } scale 0.4 rotate <20, 30, 0> } }
sphere { <2.2, 0.6, -0.5>, 0.6 pigment { checker rgb <0.9, 0.8, 0.1> rgb 0 scale <0.2, 1, 0.2> } }
