// pov-meshes.pov: flat-lit triangles, a mesh2 and discs on black, seen by a camera given by
// explicit direction / right / up vectors (no look_at) and then rotated, for the silhouette
// cross-check with POV-Ray (tests/pov_crosscheck.rs).
//   povray +Ipov-meshes.pov +Opov.png +W128 +H96 -D +FN
//   spektral render scenes/pov-meshes.pov -D width=128 -D height=96
#version 3.7;

global_settings { assumed_gamma 1.0 ambient_light rgb 1 }
background { color rgb 0 }

camera {
  location <0, 0, -8>
  direction z*1.6
  right x*image_width/image_height
  up y
  rotate <-12, 18, 0>
}

#declare Flat = texture {
  pigment { color rgb 1 }
  finish { ambient 1 diffuse 0 }
};

// A pyramid as mesh2 (4 vertices, 4 faces), scaled and rotated.
mesh2 {
  vertex_vectors { 4, <-1, 0, -1>, <1, 0, -1>, <0, 0, 1>, <0, 1.6, 0> }
  face_indices { 4, <0, 1, 2>, <0, 1, 3>, <1, 2, 3>, <2, 0, 3> }
  scale 1.1 rotate <-15, 30, 10> translate <-2.6, 0.6, 0>
  texture { Flat }
}
// A disc with a hole, tilted.
disc { <0, 0, 0>, <0.3, 1, -0.6>, 1.0, 0.45 translate <0.6, 1.4, 0.5> texture { Flat } }
// A zig-zag strip of triangles.
mesh {
  triangle { <-1.5, -1.8, 0>, <-0.9, -0.4, 0.3>, <-0.3, -1.8, 0> }
  triangle { <-0.9, -0.4, 0.3>, <-0.3, -1.8, 0>, <0.3, -0.4, -0.3> }
  triangle { <-0.3, -1.8, 0>, <0.3, -0.4, -0.3>, <0.9, -1.8, 0> }
  translate x*0.8
  texture { Flat }
}
// A smooth triangle (the normals only shade; the outline is the triangle's).
smooth_triangle { <2.2, -1.5, 0>, <0, 0, -1>, <3.6, -0.8, 1>, <0.3, 0, -1>, <2.8, 0.9, 0.4>, <0, 0.3, -1>
  texture { Flat } }
// A plain disc, scaled into an ellipse.
disc { <0, 0, 0>, z, 0.7 scale <1.5, 0.6, 1> rotate z*30 translate <2.8, 2.0, 1> texture { Flat } }
