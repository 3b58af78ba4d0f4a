camera { location <0, 0, -5> look_at 0 }
isosurface { function { x*x + y*y + z*z - 1 } accuracy -0.1 pigment { rgb 1 } }
