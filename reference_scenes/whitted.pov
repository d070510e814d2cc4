#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }
// whitted (composite): the classic Whitted scene: a mirror sphere and a glass sphere (with
// fresnel reflection) over a red/yellow checker floor, a point light and a blue sky.
camera { location <0, 1.6, -5> look_at <0, 0.9, 0> right x*image_width/image_height angle 55 }
background { rgb <0.35, 0.55, 0.95> }
light_source { <-4, 8, -6>, rgb 1 }
plane { y, -0.01 pigment { checker rgb <0.95, 0.1, 0.05> rgb <1, 0.9, 0.1> scale 0.7 } finish { diffuse 0.8 } }
sphere { <0.9, 1.2, 1.2>, 1.1
  pigment { rgb 0.05 }
  finish { ambient 0 diffuse 0.1 phong 0.8 phong_size 80 reflection 0.85 }
}
sphere { <-0.8, 0.85, -0.6>, 0.85
  pigment { rgbf <1, 1, 1, 0.95> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 120 reflection { 0.02, 1 fresnel on } }
  interior { ior 1.5 }
}
