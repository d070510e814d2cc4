// Chapter: light attenuation, none: f_at = 1, the floor is as bright far from the light as under it.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 3, -6> look_at <0, 0, 4> angle 60 }
light_source { <0, 1.5, -2> rgb 1
#ifdef (luz) attenuation none #end
}
plane { y, 0 pigment { checker rgb 0.8 rgb 0.5 } finish { ambient 0 diffuse 0.8 } }
#for (I, 0, 4)
  sphere { <-3 + 1.5 * I, 0.5, 1 + 2 * I>, 0.5 pigment { rgb <0.9, 0.5, 0.2> } finish { ambient 0 diffuse 0.8 } }
#end
