#version 3.7;
global_settings { assumed_gamma 1.0 }
// prim_union: a union used as a group: a texture on the union applies to the members
// without their own, members keep theirs, and the union transform moves all of them.
camera { location <0, 3, -6> look_at <0, 0.8, 0> right x*image_width/image_height }
light_source { <-4, 6, -5>, rgb 1 }
plane { y, -0.01 pigment { checker rgb 0.8 rgb 0.5 } }
#declare Snowman = union {
  sphere { <0, 0.5, 0>, 0.5 }
  sphere { <0, 1.2, 0>, 0.35 }
  cylinder { <0, 1.5, 0>, <0, 1.8, 0>, 0.15 pigment { rgb <0.1, 0.1, 0.1> } }
  cone { <0, 1.2, -0.3>, 0.07, <0, 1.2, -0.6>, 0 pigment { rgb <1, 0.5, 0> } }
  pigment { rgb 0.95 } finish { phong 0.3 }
}
object { Snowman translate <-1.5, 0, 0> }
object { Snowman scale 1.3 rotate y*30 translate <1.2, 0, 0.5> pigment { rgb <0.7, 0.8, 1> } }
