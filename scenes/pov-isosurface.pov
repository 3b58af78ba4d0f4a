// pov-isosurface.pov: POV-Ray's isosurface as spektral solves it (roots along the ray in
// steps bounded by max_gradient, refined to accuracy): a user function with parameters and a
// declared constant, functions.inc's f_torus in a sphere container, an f_rounded_box minus
// a sphere (CSG), a plane-like function closed by its box container, and a function sticking
// out of its container (capped by the box faces); white, lit from the camera, on black. For
// the silhouette cross-check (tests/pov_crosscheck.rs: implicit_surfaces_match_povray).
//   povray +Ipov-isosurface.pov +Opov.png +W128 +H96 -D
//   spektral render scenes/pov-isosurface.pov -D width=128 -D height=96
#version 3.7;
#include "functions.inc"

global_settings { assumed_gamma 1.0 }
background { color rgb 0 }

camera {
  location <0, 0.5, -7>
  look_at  <0, 0, 0>
  right x*image_width/image_height
  angle 55
}

light_source { <0, 0.5, -7> color rgb 1 }

#declare White = texture { pigment { color rgb 1 } finish { ambient 0 diffuse 1 } }

// A wobbly sphere: a function of four parameters called with a declared radius.
#declare Ball = function(a, b, c, r) { sqrt(a*a + b*b + c*c) - r }
#declare R = 0.9;
isosurface {
  function { Ball(x, y, z, R) + 0.15*sin(x*6)*cos(y*5) }
  contained_by { box { -1.2, 1.2 } }
  max_gradient 2
  texture { White }
  translate <-2.2, 1, 0>
}

// functions.inc's torus (internal(70)) tilted towards the camera.
isosurface {
  function { f_torus(x, y, z, 0.8, 0.3) }
  contained_by { sphere { 0, 1.2 } }
  texture { White }
  rotate <-60, 0, 0>
  translate <0.3, 1.1, 0>
}

// A rounded box (internal(60)) with a spherical bite: the isosurface as a CSG solid.
difference {
  isosurface {
    function { f_rounded_box(x, y, z, 0.2, 0.8, 0.8, 0.8) }
    contained_by { box { -1, 1 } }
  }
  sphere { <0, 0, -0.8>, 0.6 }
  texture { White }
  rotate <20, 30, 0>
  translate <2.3, 0.6, 0>
}

// A sphere of radius 1.3 in a box of half-size 1: the box's faces close it (not open), and
// an open one beside it shows only the curved parts.
isosurface {
  function { x*x + y*y + z*z - 1.69 }
  contained_by { box { -1, 1 } }
  max_gradient 3.6
  texture { White }
  rotate <30, 40, 0>
  scale 0.7
  translate <-1.6, -1.4, 0>
}
isosurface {
  function { x*x + y*y + z*z - 1.69 }
  contained_by { box { -1, 1 } }
  open
  max_gradient 3.6
  texture { White }
  rotate <30, 40, 0>
  scale 0.7
  translate <0.6, -1.4, 0>
}

// A ridged slab, y below a sine of x and z, with select() and min().
isosurface {
  function { y - select(x, 0.2*sin(x*8), min(0.1, 0.2*sin(x*4))) }
  contained_by { box { <-0.8, -0.4, -0.8>, <0.8, 0.4, 0.8> } }
  max_gradient 2.5
  texture { White }
  rotate <-25, 10, 0>
  translate <2.5, -1.5, 0>
}
