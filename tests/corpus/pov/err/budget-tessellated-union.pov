camera { location <0,0,-5> look_at 0 }
#declare T0 = torus { 1, 0.25 pigment { rgb 1 } }
#declare T1 = union { object { T0 } object { T0 translate y } }
#declare T2 = union { object { T1 } object { T1 translate y } }
#declare T3 = union { object { T2 } object { T2 translate y } }
#declare T4 = union { object { T3 } object { T3 translate y } }
#declare T5 = union { object { T4 } object { T4 translate y } }
#declare T6 = union { object { T5 } object { T5 translate y } }
#declare T7 = union { object { T6 } object { T6 translate y } }
#declare T8 = union { object { T7 } object { T7 translate y } }
#declare T9 = union { object { T8 } object { T8 translate y } }
#declare T10 = union { object { T9 } object { T9 translate y } }
#declare T11 = union { object { T10 } object { T10 translate y } }
#declare T12 = union { object { T11 } object { T11 translate y } }
#declare T13 = union { object { T12 } object { T12 translate y } }
#declare T14 = union { object { T13 } object { T13 translate y } }
object { T14 }
