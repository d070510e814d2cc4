// A unit cube centred on the origin as 12 plain triangles (no normals).
// Crease: the crease angle for luz's Phong tonalization (computed normals).
#macro FacetedCube(Crease, Tex)
  mesh {
    triangle { <-0.5, -0.5, -0.5>, <-0.5, 0.5, -0.5>, <0.5, 0.5, -0.5> }
    triangle { <-0.5, -0.5, -0.5>, <0.5, 0.5, -0.5>, <0.5, -0.5, -0.5> }
    triangle { <-0.5, -0.5, 0.5>, <0.5, -0.5, 0.5>, <0.5, 0.5, 0.5> }
    triangle { <-0.5, -0.5, 0.5>, <0.5, 0.5, 0.5>, <-0.5, 0.5, 0.5> }
    triangle { <-0.5, -0.5, -0.5>, <0.5, -0.5, -0.5>, <0.5, -0.5, 0.5> }
    triangle { <-0.5, -0.5, -0.5>, <0.5, -0.5, 0.5>, <-0.5, -0.5, 0.5> }
    triangle { <-0.5, 0.5, -0.5>, <-0.5, 0.5, 0.5>, <0.5, 0.5, 0.5> }
    triangle { <-0.5, 0.5, -0.5>, <0.5, 0.5, 0.5>, <0.5, 0.5, -0.5> }
    triangle { <-0.5, -0.5, -0.5>, <-0.5, -0.5, 0.5>, <-0.5, 0.5, 0.5> }
    triangle { <-0.5, -0.5, -0.5>, <-0.5, 0.5, 0.5>, <-0.5, 0.5, -0.5> }
    triangle { <0.5, -0.5, -0.5>, <0.5, 0.5, -0.5>, <0.5, 0.5, 0.5> }
    triangle { <0.5, -0.5, -0.5>, <0.5, 0.5, 0.5>, <0.5, -0.5, 0.5> }
    #ifdef (luz) tonalization phong crease_angle Crease #end
    texture { Tex }
  }
#end
