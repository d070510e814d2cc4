// Chapter: tonalization of one coarse sphere: flat, Gouraud, Phong (left to right).
// The Gouraud sphere loses its highlight inside large triangles; the Phong one keeps it.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 0.5, -7> look_at <0, 0, 0> angle 45 }
light_source { <-4, 6, -6> rgb 1 }
plane { y, -1.2 pigment { rgb 0.6 } }
#include "coarse_sphere.inc"
#declare T = texture { pigment { rgb <0.9, 0.3, 0.2> } finish { phong 0.6 phong_size 30 } }
object { CoarseSphere(1, T) translate -2.3 * x }
object { CoarseSphere(2, T) }
object { CoarseSphere(3, T) translate 2.3 * x }
