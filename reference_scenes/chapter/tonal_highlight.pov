// Chapter: the Gouraud highlight lost in a large triangle. A floor of two big triangles under a light close to it: Gouraud (left) interpolates the vertex colours and misses the highlight, Phong (right) evaluates it per pixel.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 4, -6> look_at <0, 0, 0> angle 60 }
#declare T = texture { pigment { rgb <0.8, 0.8, 0.7> } finish { ambient 0.05 diffuse 0.5 phong 0.8 phong_size 40 } }
light_source { <-2.1, 1, 0> rgb 0.7 }
light_source { <2.1, 1, 0> rgb 0.7 }
mesh { triangle { <-4, 0, -2>, <-0.2, 0, -2>, <-0.2, 0, 3> } triangle { <-4, 0, -2>, <-0.2, 0, 3>, <-4, 0, 3> }
  #ifdef (luz) tonalization gouraud #end texture { T } }
mesh { triangle { <0.2, 0, -2>, <4, 0, -2>, <4, 0, 3> } triangle { <0.2, 0, -2>, <4, 0, 3>, <0.2, 0, 3> }
  #ifdef (luz) tonalization phong #end texture { T } }
