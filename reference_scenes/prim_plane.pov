#version 3.7;
global_settings { assumed_gamma 1.0 }
// prim_plane: planes with non-unit normals (n normalised, d not divided by |n|,
// section 9), a tilted plane, and a far floor that reaches the 1e7 MAX_DISTANCE.
camera { location <0, 1, -5> look_at <0, 1, 0> right x*image_width/image_height }
background { rgb <0.5, 0.7, 1> }
light_source { <3, 8, -6>, rgb 1 }
plane { <0, 2, 0>, -0.5 pigment { checker rgb 0.9 rgb <0.3, 0.2, 0.1> } }
plane { <1, 0, -0.3>, 3 pigment { rgb <0.8, 0.5, 0.3> } }
plane { <-1, 0.2, 0>, 2.5 pigment { checker rgb <0.2, 0.6, 0.9> rgb 0.9 scale 0.5 } }
