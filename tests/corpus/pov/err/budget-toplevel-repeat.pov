camera { location <0,0,-5> look_at 0 }
#declare A0 = sphere { <0,0,0>, 1 pigment { rgb 1 } }
#declare A1 = union { object { A0 } object { A0 translate x } }
#declare A2 = union { object { A1 } object { A1 translate x } }
#declare A3 = union { object { A2 } object { A2 translate x } }
#declare A4 = union { object { A3 } object { A3 translate x } }
#declare A5 = union { object { A4 } object { A4 translate x } }
#declare A6 = union { object { A5 } object { A5 translate x } }
#declare A7 = union { object { A6 } object { A6 translate x } }
#declare A8 = union { object { A7 } object { A7 translate x } }
#declare A9 = union { object { A8 } object { A8 translate x } }
#declare A10 = union { object { A9 } object { A9 translate x } }
#declare A11 = union { object { A10 } object { A10 translate x } }
#declare A12 = union { object { A11 } object { A11 translate x } }
#declare A13 = union { object { A12 } object { A12 translate x } }
#declare A14 = union { object { A13 } object { A13 translate x } }
#declare A15 = union { object { A14 } object { A14 translate x } }
#declare A16 = union { object { A15 } object { A15 translate x } }
#declare A17 = union { object { A16 } object { A16 translate x } }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
object { A17 }
