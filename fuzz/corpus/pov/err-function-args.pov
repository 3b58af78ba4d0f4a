#declare A = pow(2);
