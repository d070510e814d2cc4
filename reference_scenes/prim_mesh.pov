#version 3.7;
global_settings { assumed_gamma 1.0 }
// prim_mesh: a mesh of flat triangles and smooth_triangles (vertices stored as float,
// section 9), declared once and used twice through object { } with transforms.
camera { location <0, 2.5, -5> look_at <0, 0.7, 0> right x*image_width/image_height }
light_source { <-3, 6, -5>, rgb 1 }
light_source { <4, 3, -2>, rgb 0.3 }
plane { y, -0.01 pigment { rgb 0.7 } }
#declare Pyramid = mesh {
  triangle { <-1, 0, -1>, <1, 0, -1>, <0, 1.5, 0> }
  triangle { <1, 0, -1>, <1, 0, 1>, <0, 1.5, 0> }
  smooth_triangle { <1, 0, 1>, <0.3, 0.2, 1>, <-1, 0, 1>, <-0.3, 0.2, 1>, <0, 1.5, 0>, <0, 1, 0.5> }
  smooth_triangle { <-1, 0, 1>, <-1, 0.3, 0.2>, <-1, 0, -1>, <-1, 0.3, -0.2>, <0, 1.5, 0>, <-0.5, 1, 0> }
}
object { Pyramid rotate y*20 translate <-1.4, 0, 0> pigment { rgb <0.9, 0.4, 0.2> } finish { phong 0.6 } }
object { Pyramid scale <0.8, 1.2, 0.8> rotate y*-35 translate <1.5, 0, 0.3> pigment { rgb <0.3, 0.7, 0.9> } finish { specular 0.5 } }
