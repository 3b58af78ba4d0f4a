// pov-spotlight.pov: a spotlight on a white floor, with black objects that cut shadows into
// its footprint. The spotlight is narrow and has a narrow ramp (radius 9.5°, falloff
// 10.5°), so the footprint's edge is crisp in both renderers (the silhouette test cuts at
// half the brightest pixel) and the physical spot's 1/r² (POV-Ray has none) moves it by
// less than 0.05°. spektral lowers the spotlight to a Mitsuba `spot` (see the README's
// table of POV lights); pov-parallel.pov does the same for a parallel light.
//   povray +Ipov-spotlight.pov +Opov.png +W320 +H240 -D +FN
//   spektral render scenes/pov-spotlight.pov -D width=320 -D height=240
#version 3.7;

global_settings { assumed_gamma 1.0 }
background { color rgb 0 }

camera {
  location <0, 7, -5>
  look_at  <0, 0, 0>
  right x*image_width/image_height
  angle 50
}

light_source {
  <0.5, 9, -0.5> color rgb <1, 0.9, 0.8>
  spotlight
  point_at <0, 0, 0>
  radius 9.5
  falloff 10.5
}

#declare Floor = texture { pigment { color rgb 1 } finish { ambient 0 diffuse 1 } };
#declare Black = texture { pigment { color rgb 0 } finish { ambient 0 diffuse 0 } };

plane { y, 0 texture { Floor } }

sphere { <-0.6, 1.4, 0.2>, 0.35 texture { Black } }
box { <0.3, 0.8, -0.5>, <0.9, 1.0, 0.3> rotate y*20 texture { Black } }
