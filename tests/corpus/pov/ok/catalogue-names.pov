// spektral's catalogue names in POV scenes (grammar/pov.ebnf, "spektral extensions"):
// a Schott glass, POV-Ray's own ior + dispersion law, a measured ColorChecker reflectance
// and a conductor preset.
camera { location <0, 1, -5> look_at 0 }
light_source { <5, 5, -5> color rgb 1 }
sphere { <-1.2, 0, 0>, 0.5 pigment { rgbf <1, 1, 1, 1> } interior { ior "N-BK7" } }
sphere { <0, 0, 0>, 0.5 pigment { rgbf <1, 1, 1, 1> } interior { ior 1.5 dispersion 1.05 } }
sphere { <1.2, 0, 0>, 0.5 pigment { spectrum "colorchecker:dark skin" } }
box { <-3, -0.5, -1>, <3, -0.6, 3> pigment { rgb 1 } finish { conductor "Au" } }
