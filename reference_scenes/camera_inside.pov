#version 3.7;
global_settings { assumed_gamma 1.0 }
// camera_inside: the camera inside a checkered sphere with a light inside too: the
// inside surface is lit (normal flipped toward the viewer, section 2.0); a second light
// outside reaches nothing.
camera { location <0, 0, -1> look_at <0.5, 0.2, 2> right x*image_width/image_height angle 90 }
light_source { <0, 1, 0>, rgb 1 }
light_source { <0, 0, -20>, rgb 1 }
sphere { 0, 4 pigment { checker rgb <0.9, 0.8, 0.6> rgb <0.2, 0.3, 0.6> } finish { phong 0.4 } }
sphere { <1, -0.5, 1.5>, 0.6 pigment { rgb <0.9, 0.2, 0.2> } finish { phong 0.8 } }
box { <-2, -2, 1>, <-1, -0.5, 2> pigment { rgb <0.2, 0.9, 0.3> } }
