camera { location <0, 2, -3> look_at 0 }
light_source { <0, 5, -5> color rgb 1 }
height_field { png "no-such-heights.png" smooth pigment { rgb 1 } }
