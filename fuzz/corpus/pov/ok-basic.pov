// The minimal end-to-end scene: camera, light, sphere, box, pigments and finishes.
#version 3.7;
#include "colors.inc"
camera { location <0, 2, -5> look_at <0, 1, 0> angle 60 }
light_source { <5, 10, -5> color White }
sphere { <0, 1, 0>, 1 pigment { color Red } finish { ambient 0 diffuse 0.8 } }
box { <-3, 0, -1>, <-2, 1.5, 1> pigment { rgb <0.2, 0.4, 0.9> } rotate y*30 }
