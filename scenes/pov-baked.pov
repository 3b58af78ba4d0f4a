// pov-baked.pov: procedural pigments that `spektral convert` bakes into bitmaps for
// Mitsuba: a checkered floor (a tessellated plane: atlas), a marbled sphere and a
// gradient-and-bozo sphere (Mitsuba's sphere uv), a wooden box (atlas) and a lathe vase
// with a layered granite texture (atlas). tests/pov_bake.rs renders the converted XML with
// Mitsuba and compares it block by block with spektral's render of this file.
//   spektral render scenes/pov-baked.pov -D width=96 -D height=72
//   spektral convert scenes/pov-baked.pov -o /tmp/baked/pov-baked.xml -D width=96 -D height=72
#version 3.7;

global_settings { assumed_gamma 1.0 }
background { color rgb 0 }

camera {
  location <0, 2.6, -6.5>
  look_at  <0, 0.7, 0>
  right x*image_width/image_height
  angle 48
}

light_source { <-3, 7, -5> color rgb 1.2 }
light_source { <4, 5, -6> color rgb 0.5 }

#declare Matte = finish { ambient 0 diffuse 0.9 };

plane { y, 0
  pigment { checker color rgb <0.9, 0.85, 0.7> color rgb <0.15, 0.2, 0.35> scale 0.75 }
  finish { Matte }
}

// Marble veins, turned and stretched in the pigment's own space.
sphere { <-1.7, 0.8, 0.3>, 0.8
  pigment {
    marble turbulence 0.6
    color_map { [0 rgb <0.95, 0.9, 0.85>] [0.6 rgb <0.6, 0.2, 0.15>] [1 rgb <0.1, 0.05, 0.05>] }
    scale 0.5 rotate <0, 0, 40>
  }
  finish { Matte }
}

// Gradient bands whose second colour is a bozo pattern of its own (a pigment_map).
sphere { <0.1, 0.75, 1.2>, 0.75
  pigment {
    gradient y
    pigment_map {
      [0.0 color rgb <0.1, 0.5, 0.9>]
      [0.5 bozo scale 0.3 color_map { [0 rgb <1, 0.8, 0.1>] [1 rgb <0.9, 0.2, 0.1>] }]
      [1.0 color rgb <0.1, 0.5, 0.9>]
    }
    scale 0.5
  }
  finish { Matte }
}

// A wooden box, turned about y.
box { <-0.6, 0, -0.6>, <0.6, 0.9, 0.6>
  pigment {
    wood turbulence 0.1
    color_map { [0 rgb <0.85, 0.6, 0.3>] [0.7 rgb <0.55, 0.3, 0.12>] [1 rgb <0.3, 0.15, 0.05>] }
    scale 0.15 rotate <80, 0, 0>
  }
  finish { Matte }
  rotate <0, 30, 0> translate <1.9, 0, 0.2>
}

// A vase: granite under a translucent stripe layer.
lathe {
  cubic_spline
  7,
  <0, 0>, <0.45, 0>, <0.55, 0.3>, <0.35, 0.8>, <0.3, 1.1>, <0.45, 1.4>, <0.4, 1.6>
  texture {
    pigment { granite scale 0.8 color_map { [0 rgb <0.9, 0.9, 0.85>] [1 rgb <0.2, 0.25, 0.3>] } }
    finish { Matte }
  }
  texture {
    pigment { gradient y color_map { [0.5 rgbt <1, 1, 1, 1>] [0.5 rgb <0.8, 0.1, 0.1>] [0.7 rgb <0.8, 0.1, 0.1>] [0.7 rgbt <1, 1, 1, 1>] } scale 0.4 }
  }
  translate <0.2, 0, -1.3>
}
