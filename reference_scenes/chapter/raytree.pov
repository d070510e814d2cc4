// Chapter: a ray tree several levels deep (max_trace_level 12): two facing mirrors and a glass sphere between them; every reflection and refraction is a child of the ray that met the surface.
#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 12 }
camera { location <0.8, 1.6, -4.5> look_at <0, 1, 0> angle 55 }
light_source { <-2, 5, -3> rgb 1 }
plane { y, 0 pigment { checker rgb 0.2 rgb 0.9 } finish { ambient 0.1 diffuse 0.7 } }
box { <-3.1, 0, -3>, <-3, 3, 3> pigment { rgb 0.9 } finish { ambient 0 diffuse 0.05 reflection 0.9 } }
box { <3, 0, -3>, <3.1, 3, 3> pigment { rgb 0.9 } finish { ambient 0 diffuse 0.05 reflection 0.9 } }
sphere { <0, 1, 0.5>, 0.8 pigment { rgbf <0.9, 1, 0.9, 0.9> } finish { ambient 0 diffuse 0.05 phong 0.8 reflection 0.1 } interior { ior 1.5 } }
sphere { <-1.2, 0.4, -0.8>, 0.4 pigment { rgb <0.9, 0.2, 0.1> } finish { phong 0.6 } }
