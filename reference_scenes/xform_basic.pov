#version 3.7;
global_settings { assumed_gamma 1.0 }
// xform_basic: translate, rotate (X then Y then Z, degrees, left-handed) and non-uniform
// scale (a sphere becomes an ellipsoid; normals by the inverse transpose, section 9).
camera { location <0, 3, -6> look_at <0, 0.8, 0> right x*image_width/image_height }
light_source { <-4, 6, -5>, rgb 1 }
light_source { <4, 3, -4>, rgb 0.3 }
plane { y, -0.01 pigment { rgb 0.7 } }
sphere { 0, 1 scale <1.2, 0.5, 0.7> rotate <0, 30, 20> translate <-1.8, 1, 0> pigment { rgb <0.9, 0.3, 0.2> } finish { phong 0.8 } }
box { -0.5, 0.5 scale <1, 0.3, 0.6> rotate <45, 0, 30> rotate y*15 translate <0.6, 0.9, 0> pigment { rgb <0.3, 0.8, 0.3> } finish { specular 0.6 } }
cylinder { 0, y, 0.3 scale <1, 1.5, 2> rotate z*-25 translate <2.2, 0, 0> pigment { rgb <0.3, 0.4, 0.9> } finish { phong 0.5 } }
