#version 3.7;
global_settings { assumed_gamma 1.0 }
// prim_box_huge: a box 2e9 wide as a floor. POV-Ray's box test has no 1e7 MAX_DISTANCE cut
// (a plane there would show the background near the horizon), so the box reaches it.
camera { location <0, 1, -5> look_at <0, 1, 0> right x*image_width/image_height }
light_source { <3, 8, -6>, rgb 1 }
background { rgb <0.5, 0.7, 1> }
box { <-1e9, -1, -1e9>, <1e9, -0.01, 1e9> pigment { checker rgb 0.9 rgb 0.2 } }
