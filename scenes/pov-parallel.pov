// pov-parallel.pov: a parallel light on a white floor disc, with black objects whose
// shadows are parallel projections (their size does not depend on the light's distance).
// spektral lowers the parallel light to a Mitsuba `directional` of irradiance π·colour (see
// the README's table of POV lights).
//   povray +Ipov-parallel.pov +Opov.png +W320 +H240 -D +FN
//   spektral render scenes/pov-parallel.pov -D width=320 -D height=240
#version 3.7;

global_settings { assumed_gamma 1.0 }
background { color rgb 0 }

camera {
  location <0, 7, -5>
  look_at  <0, 0, 0>
  right x*image_width/image_height
  angle 50
}

light_source { <-6, 10, -4> color rgb 0.8 parallel point_at <0, 0, 0> }

#declare Floor = texture { pigment { color rgb 1 } finish { ambient 0 diffuse 1 } };
#declare Black = texture { pigment { color rgb 0 } finish { ambient 0 diffuse 0 } };

disc { <0, 0, 0>, y, 2.2 texture { Floor } }

sphere { <-0.6, 1.4, 0.2>, 0.35 texture { Black } }
box { <0.3, 0.8, -0.5>, <0.9, 1.0, 0.3> rotate y*20 texture { Black } }
