camera { location <0, 0, -5> look_at 0 }
sphere { 0, 1 pigment { rgb 1 } }
text { ttf "timrom.ttf" "spektral" 0.2, 0 pigment { rgb <1, 0, 0> } }
