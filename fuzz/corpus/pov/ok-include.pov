// An included file declares an object; #local names stay in it.
#include "inc/thing.inc"
camera { location <0, 0, -4> look_at 0 }
object { Thing translate x }
