// Chapter: conductors from their optical constants n + ik per channel (fresnel_split with conductor): gold, copper, silver, aluminium. The reflectance, and so the colour, comes from (n, k) alone; it rises to 1 at grazing angles.
#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 6 }
camera { location <0, 2.5, -7.5> look_at <0, 0.6, 0> angle 50 }
light_source { <-5, 8, -6> rgb 1 }
plane { y, 0 pigment { checker rgb 0.15 rgb 0.85 } finish { ambient 0.1 diffuse 0.7 } }
plane { z, 10 pigment { rgb <0.4, 0.6, 0.9> } finish { ambient 1 diffuse 0 } }
#macro Metal(X, N, K)
  sphere { <X, 0.8, 0>, 0.8 pigment { rgb 0 }
    finish { ambient 0 diffuse 0
      #ifdef (luz) fresnel_split conductor N, K specular_model blinn ks_fresnel kn 200 #else reflection 0.8 #end } }
#end
Metal(-2.7, <0.143, 0.374, 1.442>, <3.983, 2.385, 1.603>)
Metal(-0.9, <0.200, 0.924, 1.102>, <3.912, 2.452, 2.142>)
Metal(0.9, <0.155, 0.117, 0.138>, <4.828, 3.122, 2.147>)
Metal(2.7, <1.657, 0.880, 0.521>, <9.224, 6.270, 4.837>)
