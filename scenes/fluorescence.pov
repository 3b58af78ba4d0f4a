// fluorescence.pov: the patches of scenes/fluorescence.xml in POV syntax, with spektral's
// `fluorescent` finish (grammar/pov.ebnf; POV-Ray 3.7 itself does not read it). Left, an
// ordinary white diffuse patch; middle, a green fluorescent dye (excitation 380 ± 12 nm,
// emission 520 ± 20 nm, quantum yield 0.8); right, an orange one (excitation 460 ± 25 nm,
// emission 590 ± 20 nm, quantum yield 0.9) on a measured-looking reflectance.
// The two fluorescent finishes lower to exactly the BSDFs of the XML scene
// (tests/fluorescence.rs). The lights cannot be the same: POV colours are RGB (spectra
// relative to D65), so the XML's 360–400 nm black light becomes a deep-violet glowing panel
// behind the camera (its short-wavelength tail still excites the green dye) plus a dim
// white point light standing in for the XML's white fill.
//   spektral render scenes/fluorescence.pov -D width=96 -D height=32
#version 3.7;

camera {
  location <0, 0, -5>
  look_at  <0, 0, 0>
  right x*image_width/image_height
  angle 30
}

// the "black light": a large violet panel behind the camera, facing the patches
box { <-20, -20, -6.01>, <20, 20, -6> pigment { color rgb <0.25, 0, 1> } finish { emission 4 } }
// dim white fill
light_source { <0, 3, -4> color rgb 0.3 }

// left: plain white diffuse
box { <-1.4, -0.4, 0>, <-0.6, 0.4, 0.05> pigment { color rgb 0.8 } finish { ambient 0 diffuse 1 } }
// middle: green dye
box { <-0.4, -0.4, 0>, <0.4, 0.4, 0.05>
  finish { fluorescent { excitation 380 excitation_width 12 emission 520 emission_width 20
                         quantum_yield 0.8 reflectance 0.1 } } }
// right: orange dye
box { <0.6, -0.4, 0>, <1.4, 0.4, 0.05>
  finish { fluorescent { excitation 460 excitation_width 25 emission 590 emission_width 20
                         quantum_yield 0.9
                         reflectance spectrum { <360, 0.1>, <500, 0.1>, <560, 0.6>, <830, 0.7> } } } }
