#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 3 }
// limit_trace_level: max_trace_level 3 between two mirrors: the fourth bounce returns
// black, not the background (section 7); the glass sphere loses depth the same way.
camera { location <0.4, 1, -1.5> look_at <0, 0.9, 2> right x*image_width/image_height }
background { rgb <0.8, 0.9, 1> }
light_source { <0, 3, -1>, rgb 1 }
plane { y, -0.01 pigment { checker rgb 0.8 rgb 0.2 } }
box { <-3, 0, 2>, <3, 2.5, 2.1> pigment { rgb 0.05 } finish { ambient 0 diffuse 0.1 reflection 0.95 } }
box { <-3, 0, -2.6>, <3, 2.5, -2.5> pigment { rgb 0.05 } finish { ambient 0 diffuse 0.1 reflection 0.95 } }
sphere { <-0.6, 0.5, 0.5>, 0.45 pigment { rgbf <1, 1, 1, 1> } finish { ambient 0 diffuse 0 } interior { ior 1.5 } }
sphere { <0.6, 0.3, 0.8>, 0.3 pigment { rgb <1, 0.3, 0.1> } }
