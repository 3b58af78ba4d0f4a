// spektral's fluorescent finish (grammar/pov.ebnf, rule `fluorescent`): a BFC-450 matrix
// file, and the parametric model with every form of its reflectance (defaults, float,
// colour, catalogue spectrum, points); declared finishes; a disc turned to the camera.
camera { location <0, 0, -5> look_at 0 }
light_source { <0, 5, -5> color rgb 1 }
#declare Dye = finish { fluorescent { excitation 400 emission 480 } };
box { <-2, -0.5, 0>, <-1, 0.5, 0.1> finish { fluorescent "inc/dye.bfc" } }
box { <-0.5, -0.5, 0>, <0.5, 0.5, 0.1>
  finish { fluorescent { excitation 380 excitation_width 12 emission 520 emission_width 20
                         quantum_yield 0.8 reflectance 0.1 } } }
disc { <1.5, 0, 0>, <0, 0, 1>, 0.5 finish { fluorescent { reflectance rgb <0.2, 0.5, 0.1> } } }
sphere { <-1.5, 1.2, 0>, 0.3 finish { fluorescent { emission 600 reflectance spectrum "colorchecker:3" } } }
sphere { <0, 1.2, 0>, 0.3
  finish { fluorescent { excitation 460 excitation_width 25 emission 590 emission_width 20
                         quantum_yield 0.9
                         reflectance spectrum { <360, 0.1>, <500, 0.1> <560, 0.6>, <830, 0.7> } } } }
sphere { <1.5, 1.2, 0>, 0.3 finish { Dye } }
