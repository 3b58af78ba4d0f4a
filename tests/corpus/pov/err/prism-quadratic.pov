camera { location <0, 0, -5> look_at 0 }
prism { quadratic_spline 0, 1, 5, <0, 0>, <1, 0>, <1, 1>, <0, 1>, <0, 0> pigment { color rgb 1 } }
