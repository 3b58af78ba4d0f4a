camera { location <0, 0, -5> look_at 0 }
mesh2 {
  vertex_vectors { 3, <0, 0, 0>, <1, 0, 0>, <0, 1, 0> }
  texture_list { 1, texture { pigment { color rgb 1 } } }
  face_indices { 1, <0, 1, 2>, 1 }
}
