camera { location <0, 0, -5> look_at 0 }
light_source { <0, 5, -5> color rgb 1 }
isosurface {
  function { x*x + y*y + z*z - 1 }
  contained_by { plane { y, 0 } }
  pigment { rgb 1 }
}
