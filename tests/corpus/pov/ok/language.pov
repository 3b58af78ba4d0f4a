// POV-Ray's language: macros with #local scopes, loops, arrays, conditions, strings,
// rand/seed, all evaluated while reading.
#version 3.7;
#declare Count = 0;
#macro Ring(N, R, Y)
  #local I = 0;
  #while (I < N)
    #local A = I * 360 / N;
    sphere { <R * cos(radians(A)), Y, R * sin(radians(A))>, 0.2 pigment { rgb <1, 0.5, 0.2> } }
    #local I = I + 1;
    #declare Count = Count + 1;
  #end
#end
#macro Twice(V) (2 * V) #end
camera { location <0, 3, -8> look_at 0 angle Twice(20) }
light_source { <4, 8, -6> rgb 1 }
Ring(6, 2, 0)
#declare Heights = array[3] { 0.5, 1, 1.5 };
#for (K, 0, dimension_size(Heights, 1) - 1)
  #switch (K)
    #case (0)
      box { <-3, 0, 2>, <-2.5, Heights[K], 2.5> pigment { rgb 0.8 } }
    #break
    #range (1, 2)
      box { <K - 1, 0, 2>, <K - 0.5, Heights[K], 2.5> pigment { rgb 0.6 } }
    #break
  #end
#end
#declare S = seed(42);
#declare Offset = rand(S);
#if (Count = 6 & strlen(concat("ab", str(Count, 0, 0))) = 3)
  sphere { <0, 1 + Offset, 0>, 0.5 pigment { rgb <0.2, 0.4, 1> } }
#else
  #error "the macro did not run six times"
#end
