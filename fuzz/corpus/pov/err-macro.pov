#macro Ball(R)
  sphere { 0, R }
#end
camera { location <0, 0, -5> look_at 0 }
