// Light sources: a point light, spotlights (defaults, an explicit cone, a tight one), a
// parallel light, all transformed with the scene.
camera { location <0, 2, -5> look_at 0 }
light_source { <0, 5, 0> color rgb 1 }
light_source { <0, 5, 0> color rgb <1, 0.5, 0.25> spotlight point_at 0 }
light_source { <2, 4, -1> color rgb 0.5 spotlight point_at <1, 0, 0> radius 10 falloff 20 }
light_source { <-2, 4, -1> color rgb 2 spotlight point_at <-1, 0, 0> radius 15 falloff 25 tightness 20 translate y }
light_source { <0, 10, -10> color rgb 0.8 parallel point_at 0 rotate y*30 }
sphere { 0, 1 pigment { color rgb 1 } }
