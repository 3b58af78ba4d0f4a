camera { location <0, 0, -5> look_at 0 }
quadric { <1, 1, 1>, 0, 0, -1 clipped_by { torus { 1, 0.2 } } pigment { color rgb 1 } }
