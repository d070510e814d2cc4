#version 3.7;
global_settings { assumed_gamma 1.0 }
// hdr_emission: emission and ambient above 1 seen directly and in a mirror, compared
// unclamped in OpenEXR (+FE): tone mapping and clipping must not happen in either renderer.
camera { location <0, 1.2, -4> look_at <0, 0.6, 0> right x*image_width/image_height }
light_source { <2, 6, -5>, rgb 1.5 }
plane { y, -0.01 pigment { rgb 0.5 } finish { reflection 0.5 } }
sphere { <-0.9, 0.6, 0>, 0.6 pigment { rgb <1, 0.8, 0.5> } finish { emission 4 diffuse 0 } }
box { <0.3, -0.01, -0.4>, <1.3, 1.2, 0.6> pigment { rgb <0.2, 0.5, 1> } finish { ambient 6 } }
