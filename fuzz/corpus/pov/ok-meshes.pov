// Triangles, meshes, discs and materials.
camera { location <0, 1, -4> look_at 0 }
light_source { <2, 4, -3> color rgb <1, 1, 1> }
triangle { <0, 0, 0>, <1, 0, 0>, <0, 1, 0> pigment { color rgb 0.5 } }
mesh {
  triangle { <0, 0, 1>, <1, 0, 1>, <0, 1, 1> }
  smooth_triangle { <1, 0, 1>, <0, 0, -1>, <1, 1, 1>, <0, 0, -1>, <0, 1, 1>, <0, 0, -1> }
  pigment { checker color rgb <1, 0, 0>, color rgb <0, 0, 1> }
}
mesh2 {
  vertex_vectors { 4, <0,0,0>, <1,0,0>, <1,1,0>, <0,1,0> }
  face_indices { 2, <0,1,2>, <0,2,3> }
  pigment { rgbf <1, 1, 1, 0.9> }
  interior { ior 1.5 }
}
disc { <0, -1, 0>, y, 2 pigment { rgb 1 } finish { emission 2 diffuse 0 } }
union {
  sphere { <-1, 0, 0>, 0.3 }
  sphere { <1, 0, 0>, 0.3 pigment { rgb <0, 1, 0> } }
  pigment { rgb <1, 1, 0> }
  finish { reflection { 0.9 metallic } diffuse 0.1 }
}
