//! Front ends: scene files → `ir::Scene`. Parsers know syntax and plugin defaults, never colour.

pub mod mitsuba;
