#version 3.7;
global_settings { assumed_gamma 1.0 }
// prim_torus: POV-Ray's torus (about the y axis; luz finds the quartic's roots itself),
// plain, scaled and rotated, with a highlight and shadows on the floor.
camera { location <0, 3, -6> look_at <0, 0.4, 0> right x*image_width/image_height }
light_source { <-4, 8, -5>, rgb 1 }
plane { y, -0.01 pigment { checker rgb 0.85 rgb 0.35 } }
torus { 1.2, 0.35 pigment { rgb <0.9, 0.4, 0.2> } finish { phong 0.6 } translate <-1.3, 0.35, 0.5> }
torus { 0.8, 0.25 scale <1, 1.5, 1> rotate <70, 20, 0> translate <1.4, 1.1, 0> pigment { rgb <0.2, 0.5, 0.9> } finish { specular 0.5 roughness 0.02 } }
