#version 3.7;
global_settings { assumed_gamma 1.0 }
// camera_angle: `angle` sets the horizontal field of view across the whole right vector
// (povray-semantics.md section 1); off-axis location and look_at.
camera {
  location <2, 3, -6>
  look_at <0, 0.5, 0>
  right x*image_width/image_height
  angle 35
}
light_source { <-4, 6, -5>, rgb 1 }
plane { y, -0.01 pigment { checker rgb <0.9, 0.9, 0.9> rgb <0.2, 0.3, 0.5> } }
sphere { <0, 1, 0>, 1 pigment { rgb <0.9, 0.5, 0.1> } }
box { <1.2, 0, -0.5>, <2, 0.8, 0.3> pigment { rgb <0.2, 0.7, 0.3> } }
