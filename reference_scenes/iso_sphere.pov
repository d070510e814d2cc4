#version 3.7;
global_settings { assumed_gamma 1.0 }
// isosurface: a sphere function in a box container (the container's top cuts it,
// closed), moved and scaled, with a shadow on the floor.
camera { location <0, 2.5, -5> look_at <0, 0.8, 0> right x*image_width/image_height angle 50 }
light_source { <-4, 8, -5> rgb 1 }
plane { y, -0.01 pigment { checker rgb 0.25 rgb 0.85 } finish { ambient 0.1 diffuse 0.7 } }
isosurface {
  function { sqrt(x * x + y * y + z * z) - 0.9 }
  contained_by { box { <-1, -1, -1>, <1, 0.6, 1> } }
  accuracy 0.001 max_gradient 1.1
  pigment { rgb <0.9, 0.4, 0.2> } finish { phong 0.6 phong_size 40 }
  scale 1.1 translate <-0.6, 1.0, 0.3>
}
isosurface {
  function { x * x + y * y + z * z - 0.25 }
  contained_by { sphere { 0, 0.7 } }
  accuracy 0.0005 max_gradient 1.5
  pigment { rgb <0.2, 0.5, 0.9> } finish { phong 0.6 }
  translate <1.3, 0.5, -0.6>
}
