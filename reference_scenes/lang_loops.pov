#version 3.7;
global_settings { assumed_gamma 1.0 }
// lang_loops: #declare, #macro with parameters, #while, #for, #if/#else, #switch, arrays
// and float functions building a grid of spheres and boxes.
camera { location <0, 5, -7> look_at <0, 0, 0> right x*image_width/image_height }
light_source { <-4, 8, -5>, rgb 1 }
plane { y, -0.01 pigment { rgb 0.7 } }
#declare Cols = array[3] { rgb <0.9, 0.2, 0.2>, rgb <0.2, 0.8, 0.3>, rgb <0.2, 0.3, 0.9> };
#macro Ball(P, R, Col)
  sphere { P, R pigment { color Col } finish { phong 0.5 } }
#end
#for (I, 0, 4)
  #declare J = -2;
  #while (J <= 2)
    #declare P = <I - 2, 0, J> * 1.1;
    #if (mod(I + J + 4, 2) = 0)
      Ball(P + y*0.4, 0.25 + 0.05*abs(J), Cols[mod(I, 3)])
    #else
      #switch (I)
        #case (1)
          box { P - <0.3, 0, 0.3>, P + <0.3, 0.5, 0.3> pigment { rgb <0.9, 0.8, 0.2> } }
        #break
        #range (2, 4)
          cylinder { P, P + y*max(0.3, sqrt(I)/3), 0.2 pigment { rgb <0.8, 0.4, 0.9> } }
        #break
        #else
          cone { P, 0.3, P + y*0.7, 0 pigment { rgb 0.95 } }
      #end
    #end
    #declare J = J + 1;
  #end
#end
