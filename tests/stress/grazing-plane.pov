// A camera grazing a huge plane, in POV: the horizon and a far sphere.
camera { location <0, 0.001, 0> look_at <0, 0, 100> angle 60 }
light_source { <0, 50, 50> color rgb 1 }
plane { y, 0 pigment { color rgb <0.8, 0.8, 0.8> } }
sphere { <0, 1, 20>, 1 pigment { color rgb <0.9, 0.3, 0.2> } }
