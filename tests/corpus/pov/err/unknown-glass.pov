camera { location <0, 0, -5> look_at 0 }
sphere { 0, 1 pigment { rgbf 1 } interior { ior "N-BK99" } }
