#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }
// refr_nested: a water sphere (ior 1.33) inside a glass sphere (ior 1.5): the interior
// list gives eta = 1.5/1.33 into the water and back (section 4.3).
camera { location <0, 1.5, -5> look_at <0, 1, 0> right x*image_width/image_height }
background { rgb <0.5, 0.6, 0.8> }
light_source { <-3, 6, -5>, rgb 1 }
// Finite floor and wall boxes: infinite checker planes put grazing refracted rays on
// squares thousands of units away, where POV-Ray's hit is unstable (see README.md).
box { <-15, -1, -15>, <15, -0.01, 3.01> pigment { checker rgb 0.95 rgb <0.4, 0.1, 0.1> scale 0.4 } }
box { <-15, -0.01, 3.01>, <15, 15, 3.5> pigment { checker rgb <0.1, 0.4, 0.2> rgb 0.9 scale 0.5 } }
sphere { <0, 1.1, 0>, 1.1 pigment { rgbf <1, 1, 1, 0.97> } finish { ambient 0 diffuse 0 } interior { ior 1.5 } }
sphere { <0.2, 1.1, 0>, 0.6 pigment { rgbf <0.7, 0.9, 1, 0.95> } finish { ambient 0 diffuse 0.02 } interior { ior 1.33 } }
