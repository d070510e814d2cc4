#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 2 }
// refr_ior1: ior 1 spheres are straight-through "continued" rays that use no trace level
// (section 4.1): with max_trace_level 2, five stacked rgbf spheres still show the floor.
camera { location <0, 1, -6> look_at <0, 1, 0> right x*image_width/image_height }
background { rgb <0.9, 0.9, 0.7> }
light_source { <2, 6, -5>, rgb 1 shadowless }
plane { -z, -5.01 pigment { checker rgb 1 rgb 0.1 } }
#declare I = 0;
#while (I < 5)
  sphere { <0, 1, I*0.7>, 1.2 - I*0.1 pigment { rgbf <0.95, 0.9, 1, 0.9> } finish { ambient 0.02 diffuse 0.05 } }
  #declare I = I + 1;
#end
