#declare F = function { x*x + Radius - 1 }
camera { location <0, 0, -5> look_at 0 }
isosurface { function { F(x, y, z) } pigment { rgb 1 } }
