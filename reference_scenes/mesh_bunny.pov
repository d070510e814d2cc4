#version 3.7;
global_settings { assumed_gamma 1.0 }
// mesh_bunny: the Stanford bunny (69,451 triangles, ../shared/models/bun_zipper.ply) as a
// mesh2 written by tools/mesh2pov into build/meshes/bunny.inc when the cross-check starts
// (the model is not committed; the scene is skipped where ../shared/models is absent).
// needs build/meshes/bunny.inc
// Flat faces, one point light, a floor a little below the lowest vertex (no contact
// shadows, section 6.3).
#include "bunny.inc"
camera { location <0.132335149, 0.296623638, -0.374475818> look_at <-0.0168403983, 0.110154204, -0.00153695047>
         right x*image_width/image_height angle 45 }
light_source { <0.86884034, 1.43867531, -0.665797504> color rgb 1 }
plane { y, 0.0329874009 - 0.002 pigment { rgb 0.6 } }
object { Bunny pigment { rgb <0.9, 0.8, 0.7> } finish { phong 0.3 } }
