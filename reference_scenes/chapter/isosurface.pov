// Chapter: implicit surfaces. Left: a sphere with sinusoidal bumps, function { sqrt(x*x + y*y + z*z) - 1 + 0.08 * sin(12 * x) * sin(12 * y) }; middle: a declared function of a rounded cube cut by its box container (not open); right: a thin shell (0.02 thick), found because max_gradient is honest.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 2, -6> look_at <0, 0.2, 0> angle 55 }
light_source { <-5, 8, -6> rgb 1 }
plane { y, -1.2 pigment { checker rgb 0.3 rgb 0.9 } finish { ambient 0.1 diffuse 0.7 } }
isosurface {
  function { sqrt(x * x + y * y + z * z) - 1 + 0.08 * sin(12 * x) * sin(12 * y) }
  contained_by { sphere { 0, 1.2 } }
  accuracy 0.001 max_gradient 2.5
  pigment { rgb <0.9, 0.5, 0.2> } finish { phong 0.5 }
  translate <-2.3, 0, 0>
}
#declare RoundCube = function { pow(x, 4) + pow(y, 4) + pow(z, 4) - 0.6 }
isosurface {
  function { RoundCube(x, y, z) }
  contained_by { box { <-0.8, -0.8, -0.8>, <0.8, 0.4, 0.8> } }
  accuracy 0.001 max_gradient 5
  pigment { rgb <0.2, 0.6, 0.9> } finish { phong 0.5 }
  rotate 30 * y
}
isosurface {
  function { abs(sqrt(x * x + y * y + z * z) - 0.8) - 0.01 }
  contained_by { box { <-1, -1, -1>, <1, 0.3, 1> } }
  open
  accuracy 0.0005 max_gradient 1.05
  pigment { rgb <0.3, 0.8, 0.3> } finish { phong 0.5 }
  translate <2.3, 0, 0>
}
