camera { location <0, 0, -5> look_at 0 }
sphere { 0, 1 pigment { rgb 1 } }
parametric { function { u } function { v } function { 0 } <0, 0>, <1, 1> contained_by { box { -1, 1 } } pigment { rgb <1, 0, 0> } }
