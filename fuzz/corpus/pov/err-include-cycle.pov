camera { location <0, 0, -5> look_at 0 }
#include "include-cycle-b.inc"
