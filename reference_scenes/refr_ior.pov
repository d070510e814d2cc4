#version 3.7;
global_settings { assumed_gamma 1.0 }
// refr_ior: three clear spheres of ior 1.1, 1.5 and 2.4 over a checker floor (Snell
// refraction, section 4.1); no reflection, so only the transmitted colour shows.
camera { location <0, 2, -6> look_at <0, 0.8, 0> right x*image_width/image_height }
background { rgb <0.4, 0.6, 0.9> }
light_source { <-3, 8, -6>, rgb 1 }
// Finite floor and wall boxes: infinite checker planes put grazing refracted rays on
// squares thousands of units away, where POV-Ray's hit is unstable (see README.md).
box { <-15, -1, -15>, <15, -0.01, 4.01> pigment { checker rgb 0.9 rgb <0.2, 0.1, 0.1> scale 0.5 } }
box { <-15, -0.01, 4.01>, <15, 15, 4.5> pigment { checker rgb <0.2, 0.6, 0.3> rgb 0.9 } }
sphere { <-2.1, 0.9, 0>, 0.9 pigment { rgbt <1, 1, 1, 1> } finish { ambient 0 diffuse 0 } interior { ior 1.1 } }
sphere { < 0.0, 0.9, 0>, 0.9 pigment { rgbt <1, 1, 1, 1> } finish { ambient 0 diffuse 0 } interior { ior 1.5 } }
sphere { < 2.1, 0.9, 0>, 0.9 pigment { rgbt <1, 1, 1, 1> } finish { ambient 0 diffuse 0 } interior { ior 2.4 } }
