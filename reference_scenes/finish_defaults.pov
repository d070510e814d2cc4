#version 3.7;
global_settings { assumed_gamma 1.0 }
// finish_defaults: the default finish (ambient 0.1, diffuse 0.6) and an object with no
// pigment at all (default black: only the highlight shows).
camera { location <0, 0.6, -4> look_at <0, 0, 0> right x*image_width/image_height }
background { rgb <0.2, 0.2, 0.3> }
light_source { <-3, 4, -4>, rgb 1 }
sphere { <-1.1, 0, 0>, 0.9 pigment { rgb <0.8, 0.7, 0.2> } }
sphere { <1.1, 0, 0>, 0.9 finish { phong 1 } }
