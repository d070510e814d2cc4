#version 3.7;
global_settings { assumed_gamma 1.0 }
// camera_sky: a tilted sky vector; up is rebuilt perpendicular to the view (section 1).
camera {
  location <0, 2, -5>
  sky <0.3, 1, 0>
  right x*image_width/image_height
  look_at <0, 0.5, 0>
}
light_source { <4, 6, -4>, rgb 1 }
plane { y, -0.01 pigment { checker rgb <0.8, 0.8, 0.6> rgb <0.3, 0.1, 0.1> } }
cylinder { <0, 0, 0>, <0, 2, 0>, 0.4 pigment { rgb <0.3, 0.6, 0.9> } }
sphere { <1.5, 0.5, 0>, 0.5 pigment { rgb <0.9, 0.9, 0.2> } }
