#version 3.7;
global_settings { assumed_gamma 1.0 }
// spot_cow (composite): Spot the cow (Keenan Crane, public domain) as a 5856-triangle
// mesh2 with smooth vertex normals (spot_cow.inc, made by tools/make_cow.sh), float
// vertices and normals, on a checker floor with a shadow and a highlight (section 9).
#include "spot_cow.inc"
camera { location <1.4, 1.6, -3.6> look_at <0, 0.75, 0> right x*image_width/image_height angle 45 }
background { rgb <0.5, 0.6, 0.8> }
light_source { <-3, 5, -4>, rgb 1 }
light_source { <3, 2, -3>, rgb 0.25 shadowless }
plane { y, -0.01 pigment { checker rgb 0.85 rgb <0.35, 0.5, 0.3> scale 0.4 } }
object { Spot_Mesh
  translate y*0.736784 rotate y*-140
  pigment { rgb <0.95, 0.85, 0.75> }
  finish { ambient 0.08 diffuse 0.7 phong 0.5 phong_size 30 }
}
