// pov-implicit.pov: POV-Ray's implicit shapes as spektral solves them (true ray
// intersections, not meshes): a quartic torus, a superellipsoid, a quadric hyperboloid cut
// by a box, a cubic monkey saddle cut by a sphere, and a quartic rounded cube cut by a
// plane, all white and lit from the camera, on black. For the silhouette cross-check
// (tests/pov_crosscheck.rs: implicit_surfaces_match_povray).
//   povray +Ipov-implicit.pov +Opov.png +W128 +H96 -D
//   spektral render scenes/pov-implicit.pov -D width=128 -D height=96
#version 3.7;

global_settings { assumed_gamma 1.0 }
background { color rgb 0 }

camera {
  location <0, 0, -6>
  look_at  <0, 0, 0>
  right x*image_width/image_height
  angle 50
}

light_source { <0, 0, -6> color rgb 1 }

#declare White = texture { pigment { color rgb 1 } finish { ambient 0 diffuse 1 } }

// (x² + y² + z² + R² − r²)² − 4R²(x² + z²) with R = 0.8, r = 0.3: a torus about y.
quartic {
  < 1, 0, 0, 0, 2, 0, 0, 2, 0, -1.46,
    0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
    1, 0, 0, 2, 0, 1.1, 0, 0, 0, 0,
    1, 0, -1.46, 0, 0.3025 >
  sturm
  bounded_by { sphere { 0, 1.2 } }
  texture { White }
  rotate x*-65
  translate <-1.7, 0.75, 0>
}

superellipsoid {
  <0.3, 0.6>
  texture { White }
  scale 0.6
  rotate <30, 25, 0>
  translate <0, 0.75, 0>
}

// x² − y² + z² − 0.15: a hyperboloid of one sheet, kept inside a box.
quadric {
  <1, -1, 1>, <0, 0, 0>, <0, 0, 0>, -0.15
  clipped_by { box { <-0.7, -0.7, -0.7>, <0.7, 0.7, 0.7> } }
  texture { White }
  rotate x*-30
  translate <1.7, 0.75, 0>
}

// y − x³ + 3xz²: a monkey saddle, kept inside a sphere.
poly {
  3, <-1, 0, 0, 0, 0, 0, 0, 3, 0, 0,
      0, 0, 0, 0, 0, 1, 0, 0, 0, 0>
  clipped_by { sphere { 0, 0.8 } }
  texture { White }
  rotate <-35, 20, 0>
  translate <-0.9, -0.9, 0>
}

// x⁴ + y⁴ + z⁴ − 0.3: a rounded cube, its top cut off by a plane.
quartic {
  < 1, 0, 0, 0, 0, 0, 0, 0, 0, 0,
    0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
    1, 0, 0, 0, 0, 0, 0, 0, 0, 0,
    1, 0, 0, 0, -0.3 >
  sturm
  clipped_by { plane { y, 0.35 } }
  bounded_by { box { -1, 1 } }
  texture { White }
  rotate <-40, 30, 0>
  translate <1.0, -0.9, 0>
}
