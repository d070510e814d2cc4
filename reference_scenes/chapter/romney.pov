// Chapter: Romney's highlight k_s (N.L)^2 / d^4 with d the distance to the light in scene units: the same sphere at d = 0.9, 1.2 and 1.6 from its light (top of the sphere) (one light per sphere, above it): the highlight dies off as 1/d^4.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 2, -9> look_at <0, 0.5, 0> angle 45 }
#declare Ds = array[3] { 0.9, 1.2, 1.6 }
#for (I, 0, 2)
  light_source { <(I - 1) * 2.4, 1.2 + Ds[I], -0.6> rgb 0.5
    #ifdef (luz) spot_exponent 0 spot_cutoff 25 #end point_at <(I - 1) * 2.4, 0, 0> }
  sphere { <(I - 1) * 2.4, 0.6, 0>, 0.6 pigment { rgb <0.3, 0.7, 0.3> }
    finish { ambient 0.1 diffuse 0.6 #ifdef (luz) specular_model romney ks 0.6 #end } }
#end
