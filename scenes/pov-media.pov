// pov-media.pov: a glowing wall behind a clear box filled with absorbing media. POV-Ray keeps
// exp(-absorption·L) of the wall's light along a path of length L through the box; spektral
// lowers the media to a homogeneous medium inside the box with σt = absorption (no
// scattering), which absorbs the same.
//   povray +Ipov-media.pov +Opov.png +W128 +H96 -D +FN File_Gamma=1.0
//   spektral render scenes/pov-media.pov -D width=128 -D height=96
#version 3.7;

global_settings { assumed_gamma 1.0 }
background { color rgb 0 }

camera {
  location <0, 0, -8>
  look_at  <0, 0, 0>
  right x*image_width/image_height
  angle 45
}

plane {
  -z, -3
  texture { pigment { color rgb 1 } finish { ambient 1 diffuse 0 } }
}

box {
  <-1.5, -1.5, -1>, <1.5, 1.5, 1>
  hollow
  pigment { color rgbt 1 }
  finish { ambient 0 diffuse 0 }
  interior { media { absorption <0.2, 0.5, 0.9> } }
  rotate y*30
}
