#version 3.7;
global_settings { assumed_gamma 1.0 }
// refl_mirror_box: two facing mirrors; the default max_trace_level 5 ends the chain in
// black, not the background (section 7).
camera { location <0.3, 1, -1.5> look_at <0, 0.9, 2> right x*image_width/image_height }
background { rgb <0.8, 0.8, 1> }
light_source { <0, 3, -1>, rgb 1 }
plane { y, -0.01 pigment { checker rgb 0.8 rgb 0.2 } }
box { <-3, 0, 2>, <3, 2, 2.1> pigment { rgb 0.05 } finish { ambient 0 diffuse 0.1 reflection 0.9 } }
box { <-3, 0, -2.6>, <3, 2, -2.5> pigment { rgb 0.05 } finish { ambient 0 diffuse 0.1 reflection 0.9 } }
sphere { <-0.5, 0.4, 0.5>, 0.4 pigment { rgb <1, 0.3, 0.1> } }
