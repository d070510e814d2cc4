#version 3.7;
global_settings { assumed_gamma 1.0 }
// area_5x5: area_light 5x5 (weights (1,2,2,2,1)/8). Shading uses only the centre; visibility is
// POV-Ray's recursive average over the grid (povray-semantics.md section 5).
// Occluders are boxes and a disc, not spheres, so POV-Ray's per-thread shadow
// cache (section 6.3) cannot change a sample.
camera { location <0, 5, -5.5> look_at <0, 0.4, 0> right x*image_width/image_height }
light_source {
  <-1.2, 4, -0.8>, rgb 1
  area_light <2.4, 0, 0>, <0, 0, 1.6>, 5, 5
}
plane { y, -0.01 pigment { rgb 0.85 } }
box { <-0.5, 0, -0.5>, <0.5, 1.5, 0.5> rotate y*25 translate <0.3, 0, 0.2> pigment { rgb <0.9, 0.4, 0.3> } }
disc { <-1.6, 1.2, 0.2>, y, 0.5 pigment { rgb <0.3, 0.5, 0.9> } }
box { <1.2, 0, -1.6>, <1.5, 2.2, -1.3> pigment { rgb <0.4, 0.8, 0.4> } }
