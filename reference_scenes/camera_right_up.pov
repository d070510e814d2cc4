#version 3.7;
global_settings { assumed_gamma 1.0 }
// camera_right_up: explicit right and up of a 2:1 image (no automatic aspect correction,
// section 1), with a mirrored (left-handed -> right-handed) right vector.
camera {
  location <0, 1.5, -5>
  right -2*x
  up y
  look_at <0, 0.7, 0>
}
light_source { <3, 5, -4>, rgb 1 }
plane { y, -0.01 pigment { checker rgb 1 rgb 0.1 } }
sphere { <-1.5, 0.7, 0>, 0.7 pigment { rgb <1, 0.2, 0.2> } }
box { <0.8, 0, -0.4>, <2.0, 1.2, 0.4> pigment { rgb <0.2, 0.3, 1> } }
