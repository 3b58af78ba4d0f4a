// pov-silhouettes.pov: flat-lit shapes on black for a silhouette comparison with POV-Ray.
// No lights: every object has `finish { ambient 1 diffuse 0 }` and a white pigment, so POV-Ray
// shows it flat white; spektral turns ambient 1 into an area emitter of radiance 1 and
// renders it flat white too. Render both at the same size, e.g.
//   povray +Ipov-silhouettes.pov +Opov.png +W320 +H240 -D +FN
//   spektral render scenes/pov-silhouettes.pov -D width=320 -D height=240
#version 3.7;

global_settings { assumed_gamma 1.0 ambient_light rgb 1 }
background { color rgb 0 }

camera {
  location <0, 3, -10>
  look_at  <0, 0.5, 0>
  right x*image_width/image_height
  angle 55
}

#declare Flat = texture {
  pigment { color rgb 1 }
  finish { ambient 1 diffuse 0 }
};

sphere   { <-3.2, 2.2, 0>, 0.8 texture { Flat } }
box      { <-0.7, 1.5, -0.7>, <0.7, 2.9, 0.7> rotate y*30 texture { Flat } }
cylinder { <2.6, 1.5, 0>, <3.8, 2.9, 0.4>, 0.45 texture { Flat } }
cone     { <-3.2, -1.2, 0>, 0.8, <-3.2, 0.4, 0>, 0.0 texture { Flat } }
torus    { 0.7, 0.22 rotate x*-60 translate <-0.4, -0.3, 0> texture { Flat } }
disc     { <1.6, -0.4, 0>, <0, 0.3, -1>, 0.7 texture { Flat } }
mesh {
  triangle { <2.6, -1.2, 0>, <3.9, -1.2, 0.5>, <3.3, 0.3, 0> }
  triangle { <3.9, -1.2, 0.5>, <4.2, 0.2, 1.0>, <3.3, 0.3, 0> }
  texture { Flat }
}
