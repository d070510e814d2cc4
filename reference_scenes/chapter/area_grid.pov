// Chapter: extended light source, POV-Ray's 4 x 4 area_light grid: 16 shadow rays on a regular lattice, the penumbra shows 16 distinct bands.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 5, -5> look_at <0, 0, 0.5> angle 50 }
light_source { <0, 5, 0> rgb 1 area_light <2, 0, 0>, <0, 0, 2>, 4, 4  }
plane { y, 0 pigment { rgb 0.85 } finish { ambient 0.1 diffuse 0.8 } }
box { <-0.7, 0, -0.7>, <0.7, 1.6, 0.7> rotate 25 * y pigment { rgb <0.9, 0.6, 0.2> } finish { ambient 0.1 diffuse 0.8 } }
