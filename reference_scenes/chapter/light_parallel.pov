// Chapter: distant light, POV-Ray's parallel light: its shadow rays stop at the plane through location (perpendicular to the light), so the high box, mostly beyond that plane, casts only a clipped sliver of shadow.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 5, -7> look_at <0, 0.5, 0> angle 55 }
light_source { <1, 1.5, -1> rgb 1 parallel point_at <0, 0, 0> }
plane { y, 0 pigment { rgb 0.85 } finish { ambient 0.1 diffuse 0.8 } }
box { <-2.2, 0, -0.4>, <-1.4, 0.8, 0.4> pigment { rgb <0.9, 0.5, 0.2> } finish { ambient 0.1 diffuse 0.8 } }
box { <1.2, 2, -0.4>, <2, 2.3, 0.4> pigment { rgb <0.2, 0.5, 0.9> } finish { ambient 0.1 diffuse 0.8 } }
