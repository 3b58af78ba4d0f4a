#declare f_odd = function { internal(43) }
camera { location <0, 0, -5> look_at 0 }
isosurface { function { f_odd(x, y, z, 1) } pigment { rgb 1 } }
