#version 3.7;
global_settings { assumed_gamma 1.0 }
// hdr_bright: values far above 1 (a light of intensity 3, strong phong highlights, a bright
// background), compared unclamped: the manifest's +FE makes both renderers write OpenEXR
// half floats, and imgdiff --hdr compares relative errors above 1.
camera { location <0, 1, -4> look_at <0, 0.5, 0> right x*image_width/image_height }
background { rgb <1.5, 2, 3> }
light_source { <-3, 5, -4>, rgb 3 }
plane { y, -0.01 pigment { checker rgb 0.9 rgb 0.3 } }
sphere { <0, 0.8, 0>, 0.8 pigment { rgb <1, 0.6, 0.3> } finish { phong 2 phong_size 20 } }
