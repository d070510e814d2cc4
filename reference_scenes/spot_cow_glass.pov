#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 6 }
// spot_cow_glass (composite): the Spot mesh2 as a shiny metallic cow reflected in a mirror
// sphere, beside a glass sphere, lit by two point lights (an area light would let its
// samples share POV-Ray's shadow cache inside one pixel, which the harness cannot check).
#include "spot_cow.inc"
camera { location <0.4, 1.6, -3.6> look_at <0.1, 0.6, 0> right x*image_width/image_height angle 55 }
background { rgb <0.6, 0.7, 0.85> }
light_source { <-2, 5, -3>, rgb 1 }
light_source { <3, 3, -4>, rgb 0.3 }
plane { y, -0.01 pigment { checker rgb 0.9 rgb 0.3 scale 0.5 } }
object { Spot_Mesh
  translate y*0.736784 rotate y*-150 translate <-0.3, 0, 0.4>
  pigment { rgb <0.9, 0.6, 0.2> }
  finish { ambient 0.05 diffuse 0.5 specular 0.6 roughness 0.03 metallic reflection { 0.1 metallic 1 } }
}
sphere { <1.3, 0.6, 0.8>, 0.6 pigment { rgb 0.1 } finish { ambient 0 diffuse 0.1 reflection 0.8 } }
sphere { <0.9, 0.35, -0.7>, 0.35 pigment { rgbf <1, 1, 1, 0.95> } finish { ambient 0 diffuse 0 reflection { 0, 1 fresnel on } } interior { ior 1.5 } }
