//! The POV-Ray writer (moving to `format::pov`): `ir::Scene` → POV-Ray SDL.

pub mod pov;
