#version 3.7;
global_settings { assumed_gamma 1.0 }
// camera_direction: no angle, no look_at; a direction of length 2 narrows the view and
// is kept as given (section 1).
camera {
  location <0, 1, -8>
  direction 2*z
  right x*image_width/image_height
  up y
}
light_source { <-3, 6, -6>, rgb 1 }
plane { y, -0.01 pigment { checker rgb 0.9 rgb <0.1, 0.4, 0.1> } }
sphere { <0, 1, 0>, 1 pigment { rgb <0.7, 0.2, 0.8> } }
sphere { <-2.5, 0.5, 2>, 0.5 pigment { rgb <0.2, 0.8, 0.8> } }
