// Chapter: POV-Ray's torus (luz solves its quartic by splitting the ray at the roots of its derivative): three tori, one seen edge-on, one tilted, one glass with a sphere inside.
#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 8 }
camera { location <0, 3, -7> look_at <0, 0.5, 0> angle 50 }
light_source { <-5, 8, -6> rgb 1 }
plane { y, -1 pigment { checker rgb 0.3 rgb 0.9 } finish { ambient 0.1 diffuse 0.7 } }
torus { 1, 0.3 pigment { rgb <0.9, 0.4, 0.2> } finish { phong 0.6 } rotate 90 * x translate <-2.4, 0.5, 0> }
torus { 1, 0.4 pigment { rgb <0.2, 0.6, 0.9> } finish { phong 0.6 } rotate <30, 0, 20> translate <0, 0.3, 1> }
torus { 0.9, 0.25 pigment { rgbf <1, 1, 1, 0.9> } finish { ambient 0 diffuse 0.1 phong 0.8 } interior { ior 1.5 }
  rotate -60 * x translate <2.4, 0.4, 0> }
sphere { <2.4, 0.4, 0>, 0.3 pigment { rgb <0.2, 0.8, 0.3> } }
