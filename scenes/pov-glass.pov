// pov-glass.pov: a glass sphere, a mirror-free diffuse box and cylinder on a plane, lit by a
// point light with fade_distance / fade_power and by a glowing disc. Used by
// tests/pov_crosscheck.rs to check `spektral convert` (POV → Mitsuba XML): Mitsuba's render
// of the translation must match spektral's render of this file.
#version 3.7;
#include "colors.inc"

global_settings { assumed_gamma 1.0 }

camera {
  location <1.5, 2.5, -5.5>
  look_at  <0, 0.7, 0>
  right x*image_width/image_height
  angle 52
}

light_source { <3, 6, -4> color rgb <1, 0.95, 0.9> fade_distance 6 fade_power 2 }

plane { y, 0 pigment { color rgb <0.7, 0.7, 0.6> } finish { ambient 0 diffuse 0.9 } }

sphere { <0, 0.8, 0>, 0.8
  material {
    texture { pigment { rgbf <0.9, 1, 0.9, 0.95> } finish { ambient 0 diffuse 0 } }
    interior { ior 1.5 }
  }
}

box { <-0.5, 0, -0.5>, <0.5, 1.2, 0.5> rotate y*25 translate <-1.9, 0, 0.9>
  pigment { color rgb <0.8, 0.3, 0.2> } finish { ambient 0 diffuse 0.8 } }

cylinder { <1.9, 0, 0.6>, <1.9, 1.1, 0.6>, 0.45
  pigment { color rgb <0.2, 0.4, 0.8> } finish { ambient 0 diffuse 0.8 } }

// A glowing disc overhead (an area emitter in spektral), facing down.
disc { <-0.5, 3.2, -0.5>, y, 0.6 pigment { color rgb 1 } finish { emission 3 diffuse 0 } }
