// Chapter: light attenuation, min(1/(c1 + c2 d + c3 d^2), 1) with c = 1, 0.25, 0.05: the chapter's compromise.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 3, -6> look_at <0, 0, 4> angle 60 }
light_source { <0, 1.5, -2> rgb 1
#ifdef (luz) attenuation quadratic 1, 0.25, 0.05 #end
}
plane { y, 0 pigment { checker rgb 0.8 rgb 0.5 } finish { ambient 0 diffuse 0.8 } }
#for (I, 0, 4)
  sphere { <-3 + 1.5 * I, 0.5, 1 + 2 * I>, 0.5 pigment { rgb <0.9, 0.5, 0.2> } finish { ambient 0 diffuse 0.8 } }
#end
