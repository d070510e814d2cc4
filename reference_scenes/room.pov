#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 6 }
// room (composite): a room made of a box seen from inside, lit by a spotlight and a 5x5
// area light in the ceiling, with a mirror on the wall, a table and a glass on it.
// Camera inside the room box and the floor plane's outside (section 4.4 interior list).
camera { location <-1.6, 1.6, -2.6> look_at <0.3, 0.8, 0.5> right x*image_width/image_height angle 70 }
light_source {
  <0, 2.7, 0>, rgb <1, 0.95, 0.85> * 0.7
  area_light <1, 0, 0>, <0, 0, 1>, 5, 5 adaptive 1
}
light_source {
  <-1.8, 2.6, -2.5>, rgb <1, 0.9, 0.6>
  spotlight point_at <0.6, 0.8, 0.6> radius 12 falloff 22 tightness 2
}
box { <-3, 0, -3>, <3, 3, 3>
  texture { pigment { rgb <0.85, 0.8, 0.7> } finish { ambient 0.08 diffuse 0.7 } }
}
plane { y, 0.001 pigment { checker rgb <0.6, 0.45, 0.3> rgb <0.4, 0.25, 0.15> scale 0.5 } finish { ambient 0.05 reflection 0.08 } }
box { <-1.5, 0.5, 2.95>, <1.5, 2.3, 2.99> pigment { rgb 0.05 } finish { ambient 0 diffuse 0.05 reflection 0.85 } }
union {
  box { <-0.2, 0.7, -0.3>, <1.4, 0.76, 1.2> }
  box { <-0.15, 0.02, -0.25>, <-0.05, 0.69, -0.15> }
  box { <1.25, 0.02, -0.25>, <1.35, 0.69, -0.15> }
  box { <-0.15, 0.02, 1.05>, <-0.05, 0.69, 1.15> }
  box { <1.25, 0.02, 1.05>, <1.35, 0.69, 1.15> }
  pigment { rgb <0.5, 0.3, 0.15> } finish { phong 0.3 }
}
cylinder { <0.6, 0.77, 0.5>, <0.6, 1.17, 0.5>, 0.15 pigment { rgbf <0.9, 1, 0.9, 0.9> } finish { ambient 0 diffuse 0.05 phong 0.8 } interior { ior 1.5 } }
box { <0.9, 0.77, 0.1>, <1.2, 0.97, 0.4> rotate y*15 pigment { rgb <0.2, 0.4, 0.8> } }
box { <-2.6, 0.02, 1.6>, <-1.8, 1.2, 2.6> pigment { rgb <0.7, 0.2, 0.2> } }
