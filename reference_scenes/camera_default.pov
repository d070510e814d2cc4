#version 3.7;
global_settings { assumed_gamma 1.0 }
// camera_default: the default camera (right <1.33,0,0>, direction z, up y at the origin),
// only moved with translate; the manifest size matches the 1.33 aspect.
camera { translate <0, 1, -4> }
light_source { <2, 5, -3>, rgb 1 }
plane { y, -0.01 pigment { checker rgb 1 rgb <0.3, 0.3, 0.6> } }
sphere { <0, 1, 0>, 0.8 pigment { rgb <1, 0.6, 0.2> } }
