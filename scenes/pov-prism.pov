// pov-prism.pov: POV-Ray's prism as spektral sweeps it: a linear_spline section with a
// hole (two sub-polygons, the even–odd rule), a conic_sweep, and a bezier_spline section,
// flat-lit on black for the silhouette cross-check (tests/pov_crosscheck.rs).
//   povray +Ipov-prism.pov +Opov.png +W128 +H96 -D
//   spektral render scenes/pov-prism.pov -D width=128 -D height=96
#version 3.7;

global_settings { assumed_gamma 1.0 }
background { color rgb 0 }

camera {
  location <0, 3.2, -5>
  look_at  <0, 0.2, 0>
  right x*image_width/image_height
  angle 50
}

#declare Flat = texture { pigment { color rgb 1 } finish { ambient 1 diffuse 0 } }

// A square frame: an outline and, inside it, a window (the even–odd rule).
prism {
  linear_sweep linear_spline
  0, 0.3, 10
  <-0.8, -0.8>, <0.6, -0.8>, <0.6, 0.6>, <-0.8, 0.6>, <-0.8, -0.8>,
  <-0.4, -0.4>, <0.2, -0.4>, <0.2, 0.2>, <-0.4, 0.2>, <-0.4, -0.4>
  texture { Flat }
  rotate y*25
  translate <-1.7, 0, 0.3>
}

// A conic sweep: the triangle grows from 0.3 of its size at y = 0.3 to full at y = 1.
prism {
  conic_sweep linear_spline
  0.3, 1, 4
  <-1, -0.8>, <1, -0.6>, <0, 1>, <-1, -0.8>
  texture { Flat }
  rotate x*180
  translate <0.1, 1.2, 0>
}

// A rounded section from four Bézier segments.
prism {
  bezier_spline
  0, 0.4, 16
  <0.8, 0>, <0.8, 0.5>, <0.3, 0.7>, <0, 0.7>,
  <0, 0.7>, <-0.5, 0.7>, <-0.8, 0.3>, <-0.8, 0>,
  <-0.8, 0>, <-0.8, -0.4>, <-0.3, -0.7>, <0, -0.7>,
  <0, -0.7>, <0.5, -0.7>, <0.8, -0.4>, <0.8, 0>
  texture { Flat }
  translate <1.7, 0, 0.2>
}
