#version 3.7;
global_settings { assumed_gamma 1.0 }
// isosurface: a torus function (major radius 0.8, minor 0.3), tilted, open, over a floor.
camera { location <0, 3, -5> look_at <0, 0.5, 0> right x*image_width/image_height angle 45 }
light_source { <3, 8, -6> rgb 1 }
plane { y, -0.01 pigment { checker rgb 0.3 rgb 0.9 } finish { ambient 0.1 diffuse 0.7 } }
isosurface {
  function { sqrt(pow(sqrt(x * x + z * z) - 0.8, 2) + y * y) - 0.3 }
  contained_by { box { <-1.2, -0.4, -1.2>, <1.2, 0.4, 1.2> } }
  open
  accuracy 0.001 max_gradient 1.2
  pigment { rgb <0.8, 0.7, 0.2> } finish { phong 0.5 }
  rotate <-35, 20, 0> translate <0, 0.9, 0>
}
