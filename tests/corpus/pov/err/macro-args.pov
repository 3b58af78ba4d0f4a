#macro Ball(R, C)
  sphere { 0, R pigment { C } }
#end
camera { location <0, 0, -5> look_at 0 }
Ball(1)
