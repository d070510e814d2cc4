// Chapter: the Phong exponent n = 1, 5, 20, 80, 300 (k_s = 0.6, k_d = 0.4): the highlight narrows as n rises. The chapter's (R.V)^n is POV-Ray's phong, so the scene renders the same in POV-Ray.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 0, -9> look_at 0 angle 50 }
light_source { <-6, 8, -8> rgb 1 }
#declare Ns = array[5] { 1, 5, 20, 80, 300 }
#for (I, 0, 4)
  sphere { <(I - 2) * 1.7, 0, 0>, 0.75 pigment { rgb <0.2, 0.4, 0.9> }
    finish { ambient 0.1 diffuse 0.4
      #ifdef (luz) specular_model phong ks 0.6 kn Ns[I]
      #else phong 0.6 phong_size Ns[I] #end } }
#end
