#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 12 }
// glass_in_glass (composite): a glass sphere (ior 1.5) holding an air bubble (ior 1), a
// high-index cube (ior 2.0) and a water sphere (ior 1.33): nested interiors, overlap
// handling and fresnel on the inner surfaces (sections 4.3, 4.4).
camera { location <0, 1.8, -4.5> look_at <0, 1.1, 0> right x*image_width/image_height angle 50 }
background { rgb <0.3, 0.35, 0.5> }
light_source { <-3, 6, -5>, rgb 1 }
light_source { <4, 3, -3>, rgb 0.3 }
// A finite floor and wall: infinite ones put grazing exit rays on checker squares thousands
// of units away, where the square depends on the 10th digit of the ray (chaotic pixels).
box { <-12, -1, -12>, <12, -0.01, 12> pigment { checker rgb 0.9 rgb <0.15, 0.3, 0.5> scale 0.4 } }
box { <-12, -0.01, 3.01>, <12, 12, 3.5> pigment { checker rgb <0.9, 0.7, 0.3> rgb 0.95 scale 0.5 } }
sphere { <0, 1.2, 0>, 1.2
  pigment { rgbf <0.95, 1, 0.97, 0.97> }
  finish { ambient 0 diffuse 0 phong 0.6 phong_size 100 reflection { 0.03, 1 fresnel on } }
  interior { ior 1.5 }
}
sphere { <-0.45, 1.55, -0.2>, 0.3
  pigment { rgbt <1, 1, 1, 1> } finish { ambient 0 diffuse 0 reflection { 0, 1 fresnel on } }
  interior { ior 1.0 }
}
box { <-0.3, -0.3, -0.3>, <0.3, 0.3, 0.3> rotate <30, 40, 0> translate <0.35, 1.0, -0.1>
  pigment { rgbf <1, 0.6, 0.5, 0.9> } finish { ambient 0 diffuse 0.05 reflection { 0, 1 fresnel on } }
  interior { ior 2.0 }
}
sphere { <-0.2, 0.7, 0.3>, 0.35
  pigment { rgbf <0.6, 0.8, 1, 0.95> } finish { ambient 0 diffuse 0.02 }
  interior { ior 1.33 }
}
