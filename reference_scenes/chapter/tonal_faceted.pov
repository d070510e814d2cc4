// Chapter: where Phong tonalization fails. The same cube with computed vertex normals: left, crease angle 100 (normals averaged across the 90-degree edges: the faces smear into a blob); right, crease angle 60 (edges kept sharp).
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 2.2, -5> look_at <0, 0, 0> angle 45 }
light_source { <-3, 5, -4> rgb 1 }
plane { y, -0.9 pigment { rgb 0.6 } }
#include "faceted_cube.inc"
#declare T = texture { pigment { rgb <0.3, 0.6, 0.9> } finish { phong 0.5 phong_size 20 } }
object { FacetedCube(100, T) rotate 35 * y translate -1.1 * x }
object { FacetedCube(60, T) rotate 35 * y translate 1.1 * x }
