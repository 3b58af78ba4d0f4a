// Implicit shapes (a quadric clipped by a box, a superellipsoid, an inverted cubic) and
// their clips as the IR holds them; a prism; a mesh2 with a texture_list split by texture.
camera { location <0, 0, -5> look_at 0 }
light_source { <0, 5, -5> color rgb 1 }
quadric {
  <1, 1, 0>, <0, 0, 0>, <0, 0, 0>, -0.25
  clipped_by { box { -1, 1 } }
  pigment { color rgb <1, 0, 0> }
  translate x
}
superellipsoid { <0.5, 1> pigment { color rgb 1 } scale 0.5 }
cubic {
  <1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0>
  inverse
  clipped_by { sphere { 0, 1 } plane { z, 0 } }
  pigment { color rgb 0.5 }
}
prism { 0, 1, 4, <0, 0>, <1, 0>, <0, 1>, <0, 0> pigment { color rgb 1 } }
mesh2 {
  vertex_vectors { 4, <0, 0, 0>, <1, 0, 0>, <1, 1, 0>, <0, 1, 0> }
  texture_list { 2, texture { pigment { color rgb <0, 1, 0> } } texture { pigment { color rgb <0, 0, 1> } } }
  face_indices { 2, <0, 1, 2>, 0, <0, 2, 3>, 1 }
}
