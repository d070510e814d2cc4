#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }
// refr_tir: a glass cube turned on its edge over a checker floor: rays inside hit faces
// beyond the critical angle and are totally reflected (section 4.1), with the TIR
// child added without the fil factor.
camera { location <0, 2, -6> look_at <0, 1, 0> right x*image_width/image_height }
background { rgb <0.3, 0.4, 0.7> }
light_source { <-4, 7, -5>, rgb 1 }
plane { y, -0.01 pigment { checker rgb <0.9, 0.9, 0.2> rgb <0.1, 0.2, 0.5> scale 0.5 } }
box { <-1, -1, -1>, <1, 1, 1>
  rotate <35, 45, 0> translate <0, 1.7, 0>
  pigment { rgbf <0.9, 1, 0.95, 0.95> }
  finish { ambient 0 diffuse 0.05 }
  interior { ior 1.6 }
}
