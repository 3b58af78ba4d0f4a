//! The translator's second half: `ir::Scene` → scene text for another renderer.
//!
//! `convert` is parse + emit: a front end (`parse::mitsuba`) reads a file into the IR, an
//! emitter here writes the IR back out. What a target cannot express is either an error
//! located at the IR node that holds it, or an approximation listed in the result's notes
//! (and in a comment beside the value in the text).

pub mod mitsuba;
pub mod upsample;

pub use mitsuba::{EmitOptions, Emitted, to_mitsuba_xml, to_mitsuba_xml_with};
