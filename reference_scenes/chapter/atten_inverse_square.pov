// Chapter: light attenuation, 1/d^2: physically right for a point source, but it falls off too fast for the eye (the light is brightened 20x).
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 3, -6> look_at <0, 0, 4> angle 60 }
light_source { <0, 1.5, -2> rgb 20
#ifdef (luz) attenuation inverse_square #end
}
plane { y, 0 pigment { checker rgb 0.8 rgb 0.5 } finish { ambient 0 diffuse 0.8 } }
#for (I, 0, 4)
  sphere { <-3 + 1.5 * I, 0.5, 1 + 2 * I>, 0.5 pigment { rgb <0.9, 0.5, 0.2> } finish { ambient 0 diffuse 0.8 } }
#end
