camera { location <0,0,-5> look_at 0 }
#declare A = array[1000000];
#declare A[0] = 1;
#declare I = 0;
#while (I < 20000) #declare B = A[0]; #declare I = I + 1; #end
