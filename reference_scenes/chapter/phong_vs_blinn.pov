// Chapter: Phong (top) against Blinn (bottom) with the same exponents n = 10, 40, 160: for one n, Blinn's (N.H)^n gives a wider highlight than Phong's (R.V)^n. Bottom right: Blinn given by its half-intensity angle, blinn_half_angle 8 (n = -ln 2 / ln cos 8 = 71.4). POV-Ray's equivalents (phong, and specular with roughness 1/n) render the same image.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 0, -9> look_at 0 angle 45 }
light_source { <-6, 8, -8> rgb 1 }
#declare Ns = array[3] { 10, 40, 160 }
#for (I, 0, 2)
  sphere { <(I - 1) * 2, 1.05, 0>, 0.9 pigment { rgb <0.8, 0.2, 0.2> }
    finish { ambient 0.1 diffuse 0.5
      #ifdef (luz) specular_model phong ks 0.5 kn Ns[I] #else phong 0.5 phong_size Ns[I] #end } }
  sphere { <(I - 1) * 2, -1.05, 0>, 0.9 pigment { rgb <0.8, 0.2, 0.2> }
    finish { ambient 0.1 diffuse 0.5
      #ifdef (luz) specular_model blinn ks 0.5
        #if (I < 2) kn Ns[I] #else blinn_half_angle 8 #end
      #else specular 0.5 roughness (I < 2 ? 1 / Ns[I] : -ln(cos(radians(8))) / ln(2))
      #end } }
#end
