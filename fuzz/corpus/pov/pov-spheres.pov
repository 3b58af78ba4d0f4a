// pov-spheres.pov: a few coloured spheres on a plane, one point light, a camera.
// Renders in POV-Ray 3.7 (povray +Ipov-spheres.pov +W320 +H240) and in spektral
// (spektral render scenes/pov-spheres.pov); see grammar/pov.ebnf for the subset.
#version 3.7;
#include "colors.inc"

global_settings { assumed_gamma 1.0 }

camera {
  location <0, 2, -6>
  look_at  <0, 0.8, 0>
  angle 50
}

light_source { <-4, 8, -6> color White }

#declare Matte = finish { ambient 0 diffuse 0.8 };

plane { y, 0
  pigment { color Gray50 }
  finish { Matte }
}

sphere { <-1.6, 0.8, 0>, 0.8
  pigment { color Red }
  finish { Matte }
}

sphere { <0, 0.8, 0.6>, 0.8
  pigment { rgb <0.2, 0.8, 0.3> }
  finish { Matte }
}

sphere { <1.6, 0.8, 0>, 0.8
  pigment { color rgb <0.2, 0.3, 0.9> }
  finish { Matte }
}

// A small mirror ball in front.
sphere { <0.7, 0.35, -1.4>, 0.35
  pigment { White }
  finish { ambient 0 diffuse 0 reflection 0.9 }
}
