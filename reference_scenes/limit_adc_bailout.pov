#version 3.7;
global_settings { assumed_gamma 1.0 adc_bailout 0.05 max_trace_level 20 }
// limit_adc_bailout: adc_bailout 0.05: weak transmitted rays (trans <= bailout) are not
// created and reflected rays below the weight are black (section 7).
camera { location <0, 1.2, -5> look_at <0, 1, 0> right x*image_width/image_height }
background { rgb <0.9, 0.8, 0.5> }
light_source { <-3, 6, -5>, rgb 1 }
plane { y, -0.01 pigment { checker rgb 0.9 rgb 0.1 } finish { reflection 0.3 } }
sphere { <-1.6, 1, 0>, 0.9 pigment { rgbt <1, 1, 1, 0.04> } interior { ior 1.2 } }
sphere { <0, 1, 0>, 0.6 pigment { rgbf <0.2, 1, 0.2, 0.3> } finish { reflection 0.2 } interior { ior 1.3 } }
sphere { <1.6, 1, 0>, 0.9 pigment { rgb 0.1 } finish { reflection 0.6 } }
box { <-3, 0, 1.5>, <3, 2.5, 1.6> pigment { rgb 0.1 } finish { reflection 0.7 } }
