// Chapter: distant light, the chapter's distant light (luz-only 'distant'), same direction: constant luminance and shadows from everything along the direction, so the high box shadows the floor too.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 5, -7> look_at <0, 0.5, 0> angle 55 }
light_source { <1, 1.5, -1> rgb 1 parallel #ifdef (luz) distant #end point_at <0, 0, 0> }
plane { y, 0 pigment { rgb 0.85 } finish { ambient 0.1 diffuse 0.8 } }
box { <-2.2, 0, -0.4>, <-1.4, 0.8, 0.4> pigment { rgb <0.9, 0.5, 0.2> } finish { ambient 0.1 diffuse 0.8 } }
box { <1.2, 2, -0.4>, <2, 2.3, 0.4> pigment { rgb <0.2, 0.5, 0.9> } finish { ambient 0.1 diffuse 0.8 } }
