camera { location <0, 0, -5> look_at 0 }
sphere { 0, 1 finish { fluorescent { reflectance spectrum { <400, 0.2>, <500, 0.3>, <450, 0.4> } } } }
