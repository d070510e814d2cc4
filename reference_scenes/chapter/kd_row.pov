// Chapter: diffuse reflection. Five spheres with k_d rising from 0.1 to 0.9 (k_a = 0.1, no highlight).
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 0, -9> look_at 0 angle 50 }
light_source { <-6, 8, -8> rgb 1 }
#for (I, 0, 4)
  sphere { <(I - 2) * 1.7, 0, 0>, 0.75
    pigment { rgb <0.9, 0.8, 0.3> } finish { ambient 0.1 diffuse 0.1 + 0.2 * I } }
#end
