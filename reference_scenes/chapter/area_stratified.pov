// Chapter: extended light source, stratified-jittered sampling (area_samples 16, area_seed 1): the same 16 rays per point, jittered in their strata, turn the bands into fine noise that converges.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 5, -5> look_at <0, 0, 0.5> angle 50 }
light_source { <0, 5, 0> rgb 1 area_light <2, 0, 0>, <0, 0, 2>, 4, 4 #ifdef (luz) area_samples 16 area_seed 1 #end }
plane { y, 0 pigment { rgb 0.85 } finish { ambient 0.1 diffuse 0.8 } }
box { <-0.7, 0, -0.7>, <0.7, 1.6, 0.7> rotate 25 * y pigment { rgb <0.9, 0.6, 0.2> } finish { ambient 0.1 diffuse 0.8 } }
