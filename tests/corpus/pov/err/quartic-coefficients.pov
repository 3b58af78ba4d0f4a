camera { location <0, 0, -5> look_at 0 }
quartic { <1, 2, 3> pigment { color rgb 1 } }
