// Chapter: the spot model I cos^c(theta) inside the cut-off gamma: left c = 0, gamma = 15 (hard edge); middle c = 10, gamma = 20; right c = 80, gamma = 30 (the exponent, not the cut-off, shapes the pool). POV-Ray's spotlight with radius = falloff = gamma and tightness c is the same model.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 9, -9> look_at <0, 0, 0.5> angle 60 }
#declare Cs = array[3] { 0, 10, 80 }
#declare Gs = array[3] { 15, 20, 30 }
#for (I, 0, 2)
  light_source { <(I - 1) * 4, 6, 0> rgb 1
  #ifdef (luz) spot_exponent Cs[I] spot_cutoff Gs[I]
  #else spotlight radius Gs[I] falloff Gs[I] tightness Cs[I] #end
    point_at <(I - 1) * 4, 0, 0> }
#end
plane { y, 0 pigment { rgb 0.8 } finish { ambient 0.02 diffuse 0.9 } }
