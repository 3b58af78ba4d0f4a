camera { location <0, 0, -5> look_at 0 }
sphere { 0, 1 pigment { rgb 1 } }
blob { threshold 0.5 sphere { <0, 0, 0>, 1, 1 } pigment { rgb <1, 0, 0> } }
