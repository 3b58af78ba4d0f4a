/* Declarations, expressions, identifiers of every kind. /* nested */ comment */
#declare R = sqrt(4) / 2;                // 1
#declare Up = <0, R * 2, 0>;
#declare C = rgb <1, 0.5, 0.25> * 0.8;
#local Deg = degrees(pi / 2);            // 90
#declare Shiny = finish { diffuse 0.5 phong 1 };
#declare Paint = pigment { C };
#declare Tx = texture { pigment { Paint } finish { Shiny } };
#declare Move = transform { rotate z*Deg translate Up };
#declare Ball = sphere { 0, R texture { Tx } };
camera { location <0, 0, -10> direction z right x*4/3 up y }
light_source { <0, 10, -10>, rgb 1 fade_distance 5 fade_power 2 }
object { Ball transform Move }
object { Ball scale <1, 2, 1> translate <max(1, 2, 3), -min(1, 2), abs(-1)> pigment { rgb Up.y / 4 } }
sphere { <pow(2, 3), 0, 0>, 0.5 matrix <1,0,0, 0,1,0, 0,0,1, 0,1,0> material { texture { Tx } } }
