#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }
// refr_fresnel_inplane: fresnel glass with the camera inside the back-wall plane
// (plane { z, 3.01 }: inside z < 3.01). Primary rays start with that plane in their interior
// list, so every internal reflection in the glass gets n = 1, F = 0, refl = min: the
// POV-Ray 3.7 ComputeRelativeIOR bug of section 4.4, reproduced on purpose.
camera { location <0, 1.2, -4> look_at <0, 1, 0> right x*image_width/image_height }
background { rgb <0.2, 0.3, 0.5> }
light_source { <-3, 6, -5>, rgb 1 }
plane { z, 3.01 pigment { rgb <0.9, 0.8, 0.2> } }  // plain: a checker is unstable at far grazing hits
// A finite floor: an infinite one puts grazing exit rays on checker squares thousands
// of units away, where the square depends on the 10th digit of the ray (chaotic pixels).
box { <-12, -1, -12>, <12, -0.01, 12> pigment { checker rgb 0.9 rgb 0.2 scale 0.5 } }
sphere { <0, 1, 0>, 1
  pigment { rgbf <1, 1, 1, 1> }
  finish { ambient 0 diffuse 0 reflection { 0.15, 1 fresnel on } }
  interior { ior 1.5 }
}
