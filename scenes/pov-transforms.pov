// pov-transforms.pov: flat-lit shapes on black under rotate / scale / matrix transforms,
// seen by a rolled camera (sky, right, up, angle), for the silhouette cross-check with
// POV-Ray (tests/pov_crosscheck.rs). No lights: `ambient 1 diffuse 0` on a white pigment
// is flat white in POV-Ray and an area emitter of radiance 1 in spektral.
//   povray +Ipov-transforms.pov +Opov.png +W128 +H96 -D +FN
//   spektral render scenes/pov-transforms.pov -D width=128 -D height=96
#version 3.7;

global_settings { assumed_gamma 1.0 ambient_light rgb 1 }
background { color rgb 0 }

camera {
  location <4, 5, -9>
  up y
  right x*image_width/image_height
  sky <0.25, 1, 0>
  angle 48
  look_at <0.3, 0.6, 0.5>
}

#declare Flat = texture {
  pigment { color rgb 1 }
  finish { ambient 1 diffuse 0 }
};

// An ellipsoid: a scaled, rotated sphere.
sphere { <0, 0, 0>, 1 scale <1.4, 0.5, 0.7> rotate <20, 35, -30> translate <-2.4, 2.2, 0.5>
  texture { Flat } }
// A sheared box by matrix (row form: x' = a·x + d·y + g·z + j).
box { <-0.6, -0.6, -0.6>, <0.6, 0.6, 0.6>
  matrix < 1,    0,   0.2,
           0.5,  1,   0,
           0,    0.3, 1,
           0.8,  2.3, 0.4 >
  texture { Flat } }
// A cylinder rotated about all three axes.
cylinder { <0, -0.9, 0>, <0, 0.9, 0>, 0.35 rotate <40, 0, 70> translate <3.1, 2.0, 1.2>
  texture { Flat } }
// A torus tilted and squashed.
torus { 0.8, 0.25 scale <1, 1, 0.6> rotate <70, 20, 0> translate <-1.8, -0.6, -0.5>
  texture { Flat } }
// A cone lying down.
cone { <0, 0, 0>, 0.6, <1.6, 0, 0>, 0.1 rotate y*-40 translate <0.6, -0.9, -0.8>
  texture { Flat } }
// A union moved as one.
union {
  sphere { <0, 0, 0>, 0.45 }
  box { <-0.3, -1.0, -0.3>, <0.3, 0, 0.3> }
  rotate z*25
  translate <3.2, -0.4, -1.5>
  texture { Flat }
}
