#version 3.7;
global_settings { assumed_gamma 1.0 }
// refl_metallic: reflection { 0.9 metallic 1 }: the reflection tinted by a gold pigment (section 2.2).
camera { location <0, 1.6, -5> look_at <0, 0.8, 0> right x*image_width/image_height }
background { rgb <0.3, 0.5, 0.8> }
light_source { <-4, 6, -5>, rgb 1 }
plane { y, -0.01 pigment { checker rgb 0.9 rgb <0.1, 0.1, 0.1> } }
sphere { <-2.2, 0.5, 1.5>, 0.5 pigment { rgb <0.9, 0.2, 0.2> } }
box { <1.6, 0, 1>, <2.4, 1.6, 1.8> pigment { rgb <0.2, 0.8, 0.3> } }
sphere { <0, 1, 0>, 1
  pigment { rgb <1, 0.7, 0.2> }
  finish { ambient 0 diffuse 0.1 reflection { 0.9 metallic 1 } }
}
