#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }
// camera_in_glass: the camera inside a glass sphere (ior 1.3) that also contains a plane's
// inside: primary rays start with both interiors, planes first (section 4.4), so the
// first refraction leaves the glass with eta = 1.3.
camera { location <0, 1, -2> look_at <0, 0.8, 0> right x*image_width/image_height }
background { rgb <0.4, 0.5, 0.7> }
light_source { <-3, 6, -5>, rgb 1 }
// Finite floor and wall boxes: infinite checker planes put grazing refracted rays on
// squares thousands of units away, where POV-Ray's hit is unstable (see README.md).
box { <-15, -1, -15>, <15, -0.01, 4.01> pigment { checker rgb 0.9 rgb <0.2, 0.2, 0.3> scale 0.5 } }
plane { z, 4.01 pigment { rgb <0.9, 0.6, 0.2> } }  // plain: the camera is inside this plane
sphere { <0, 1, -1.5>, 1.5
  pigment { rgbf <1, 1, 1, 1> }
  finish { ambient 0 diffuse 0 reflection { 0.05, 1 fresnel on } }
  interior { ior 1.3 }
}
sphere { <0.8, 0.6, 1.5>, 0.6 pigment { rgb <0.9, 0.2, 0.2> } finish { phong 0.7 } }
