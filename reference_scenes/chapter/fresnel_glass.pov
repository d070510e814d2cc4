// Chapter: exact Fresnel on glass (ior 1.5, fresnel_split): the reflected child gets F_r and the refracted one F_t = 1 - F_r, so the sphere is almost transparent face-on (F_r = 0.04) and a mirror at its rim; total internal reflection inside.
#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 10 }
camera { location <0, 2, -6> look_at <0, 0.6, 0> angle 50 }
light_source { <-5, 8, -6> rgb 1 }
plane { y, 0 pigment { checker rgb <0.9, 0.2, 0.2> rgb 0.9 } finish { ambient 0.1 diffuse 0.7 } }
plane { z, 8 pigment { checker rgb <0.2, 0.3, 0.9> rgb 0.9 } finish { ambient 0.1 diffuse 0.7 } }
sphere { <0, 1, 0>, 1
  pigment { rgbt 1 }
  finish { ambient 0 diffuse 0
    #ifdef (luz) fresnel_split #else reflection { 0, 1 fresnel } #end }
  interior { ior 1.5 } }
