#version 3.7;
global_settings { assumed_gamma 1.0 }
// prim_mesh2: mesh2 with normal_indices (an octahedron with smooth normals) and mesh2
// whose normal_vectors count equals the vertex count and has no normal_indices (the face
// indices are used for the normals, section 9), one face flat (3 equal normals).
camera { location <0, 2.5, -5> look_at <0, 0.9, 0> right x*image_width/image_height }
light_source { <-3, 6, -5>, rgb 1 }
light_source { <4, 3, -2>, rgb 0.3 }
plane { y, -0.01 pigment { rgb 0.7 } }
mesh2 {
  vertex_vectors { 6, <1, 0, 0>, <-1, 0, 0>, <0, 1, 0>, <0, -1, 0>, <0, 0, 1>, <0, 0, -1> }
  normal_vectors { 6, <1, 0, 0>, <-1, 0, 0>, <0, 1, 0>, <0, -1, 0>, <0, 0, 1>, <0, 0, -1> }
  face_indices { 8, <0, 2, 4>, <2, 1, 4>, <1, 3, 4>, <3, 0, 4>, <0, 5, 2>, <2, 5, 1>, <1, 5, 3>, <3, 5, 0> }
  normal_indices { 8, <0, 2, 4>, <2, 1, 4>, <1, 3, 4>, <3, 0, 4>, <0, 5, 2>, <2, 5, 1>, <1, 5, 3>, <3, 5, 0> }
  pigment { rgb <0.9, 0.5, 0.2> } finish { phong 0.7 }
  rotate y*25 translate <-1.3, 1.1, 0>
}
mesh2 {
  vertex_vectors { 5, <-0.8, 0, -0.8>, <0.8, 0, -0.8>, <0.8, 0, 0.8>, <-0.8, 0, 0.8>, <0, 1.6, 0> }
  normal_vectors { 5, <-1, 0.5, -1>, <1, 0.5, -1>, <1, 0.5, 1>, <-1, 0.5, 1>, <0, 1, 0> }
  face_indices { 4, <0, 1, 4>, <1, 2, 4>, <2, 3, 4>, <3, 0, 4> }
  pigment { rgb <0.3, 0.7, 0.9> } finish { specular 0.6 }
  rotate y*-30 translate <1.4, 0, 0>
}
mesh2 {
  vertex_vectors { 3, <-0.5, 0, -1.8>, <0.5, 0, -1.8>, <0, 0.8, -1.6> }
  normal_vectors { 1, <0, 0.3, -1> }
  face_indices { 1, <0, 1, 2> }
  normal_indices { 1, <0, 0, 0> }
  pigment { rgb <0.9, 0.9, 0.3> }
}
