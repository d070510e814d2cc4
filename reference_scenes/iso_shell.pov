#version 3.7;
global_settings { assumed_gamma 1.0 }
// isosurface: a thin spherical shell (0.04 thick) cut open by its box container,
// seen from above so the inner wall shows; open container.
camera { location <0, 4, -4> look_at <0, 0.6, 0> right x*image_width/image_height angle 45 }
light_source { <-3, 9, -4> rgb 1 }
plane { y, -0.01 pigment { checker rgb 0.3 rgb 0.9 } finish { ambient 0.1 diffuse 0.7 } }
isosurface {
  function { abs(sqrt(x * x + y * y + z * z) - 0.9) - 0.02 }
  contained_by { box { <-1, -1, -1>, <1, 0.35, 1> } }
  open
  accuracy 0.001 max_gradient 1.05
  pigment { rgb <0.3, 0.8, 0.4> } finish { phong 0.4 }
  translate <0, 0.95, 0>
}
