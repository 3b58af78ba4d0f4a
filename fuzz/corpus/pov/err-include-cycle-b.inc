#declare B = 1;
#include "include-cycle.pov"
