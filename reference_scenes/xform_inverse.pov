#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }
// xform_inverse: `inverse` turns an object inside out. Shading is unchanged (the normal is
// flipped toward the viewer anyway, section 2.0), but the inverse floor plane now contains
// the camera, so fresnel internal reflections in the glass get refl = min (section 4.4),
// and the inverse red sphere (which now also contains the camera, with ior 1 like the
// plane, so the order of the two in the list does not matter) shades as before.
camera { location <0, 1.5, -4.5> look_at <0, 1, 0> right x*image_width/image_height }
background { rgb <0.3, 0.4, 0.6> }
light_source { <-3, 6, -5>, rgb 1 }
// The inverse floor plane is plain and the wall a finite box: far grazing hits on an
// infinite checker plane are unstable in POV-Ray (see README.md).
plane { y, -0.01 inverse pigment { rgb <0.5, 0.55, 0.7> } }
box { <-15, -0.01, 3.01>, <15, 15, 3.5> pigment { checker rgb <0.9, 0.5, 0.2> rgb 0.9 } }
sphere { <-1, 1, 0>, 0.9
  pigment { rgbf <1, 1, 1, 1> }
  finish { ambient 0 diffuse 0 reflection { 0.1, 1 fresnel on } }
  interior { ior 1.5 }
}
sphere { <1.2, 0.8, 0.5>, 0.8 inverse
  pigment { rgb <0.9, 0.2, 0.2> } finish { phong 0.8 }
}
