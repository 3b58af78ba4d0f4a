// pov-text.pov: TrueType text from POV-Ray's own fonts (cyrvetic.ttf, found through the
// library path like an include; spektral ships no fonts), extruded by its thickness and
// spaced by an offset, turned so that the sides show. Flat-lit on black for the silhouette
// cross-check. POV-Ray starts the string at the first glyph's left edge (its side bearing
// dropped): without that the whole string sat 0.08 units to the right (IoU 0.66).
//   povray +Ipov-text.pov +Opov.png +W128 +H96 -D +FN
//   spektral render scenes/pov-text.pov -D width=128 -D height=96
#version 3.7;

global_settings { assumed_gamma 1.0 }
background { color rgb 0 }

camera {
  location <0.95, 1.0, -2.2>
  look_at  <0.95, 0.3, 0>
  right x*image_width/image_height
  angle 55
}

text {
  ttf "cyrvetic.ttf" "Rg8" 0.6, <0.05, 0, 0>
  texture { pigment { color rgb 1 } finish { ambient 1 diffuse 0 } }
  rotate y*-12
}
