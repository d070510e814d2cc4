#version 3.7;
global_settings { assumed_gamma 1.0 }
// prim_smooth_triangle: smooth_triangles with non-unit vertex normals (normalised at parse
// time, shading normal = normalised barycentric sum, section 9).
camera { location <0, 1.5, -4> look_at <0, 0.8, 0> right x*image_width/image_height }
light_source { <-3, 5, -5>, rgb 1 }
plane { y, -0.01 pigment { rgb 0.6 } }
smooth_triangle {
  <-2, 0.2, 0>, <-1, 0.5, -1>,
  <0, 0.2, 0>, <1, 0.5, -2>,
  <-1, 1.9, 0.3>, <0, 3, -1>
  pigment { rgb <0.9, 0.5, 0.2> } finish { phong 0.8 phong_size 30 }
}
smooth_triangle {
  <0.2, 0.2, 0>, <-0.5, 0.2, -1>,
  <2.2, 0.4, 0.4>, <0.7, 0, -1>,
  <1.2, 1.9, 0>, <0, 0.9, -0.4>
  pigment { rgb <0.3, 0.6, 0.9> } finish { specular 0.7 roughness 0.03 }
}
