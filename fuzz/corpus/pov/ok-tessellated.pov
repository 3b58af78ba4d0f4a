// Shapes lowered to triangle meshes (snapshots summarise large meshes).
camera { location <0, 2, -6> look_at <0, 0.5, 0> }
light_source { <3, 6, -4> color rgb 1 }
plane { y, -1 pigment { rgb 0.5 } }
cylinder { <0, 0, 0>, <0, 1, 0>, 0.5 open pigment { rgb 1 } }
cone { <2, 0, 0>, 0.5, <2, 1, 0>, 0 pigment { rgb 1 } }
torus { 1, 0.25 rotate x*90 translate <-2, 1, 0> pigment { rgb 1 } }
