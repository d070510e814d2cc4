#version 3.7;
global_settings { assumed_gamma 1.0 }
// finish_phong: phong 0.9 phong_size 20 alone: untinted highlight of the mirrored view ray (section 2.1).
camera { location <0, 0.6, -4> look_at <0, 0, 0> right x*image_width/image_height }
background { rgb <0.05, 0.05, 0.1> }
light_source { <-3, 4, -4>, rgb 1 }
light_source { <4, 1, -2>, rgb <0.3, 0.3, 0.4> }
sphere { <0, 0, 0>, 1.1
  pigment { rgb <0.9, 0.5, 0.2> }
  finish { ambient 0 diffuse 0 phong 0.9 phong_size 20 }
}
plane { y, -1.12 pigment { rgb 0.5 } finish { ambient 0.05 diffuse 0.5 } }
