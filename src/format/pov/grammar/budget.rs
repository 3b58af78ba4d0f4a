//! What reading a scene may spend, so that an endless `#while` or a runaway macro is a
//! located error instead of a hang or exhausted memory, while long legitimate scenes
//! (POV-Ray's `tracevines.pov` runs 22 M tokens, which POV-Ray parses in 7.4 s) are read:
//!
//! - work: the parse stops after `MAX_TOKENS` tokens, deterministically, so a scene reads
//!   or fails the same way on every machine and at any load;
//! - time: a backstop for tokens that each cost much (`PARSE_SECONDS` of wall-clock time,
//!   looked at every `CHECK_EVERY` tokens), far above what `MAX_TOKENS` takes;
//! - memory: the parse stops when the scene has emitted more than `MAX_ITEMS` items
//!   (objects, declarations) or a string would grow past `MAX_STRING` bytes.

use std::time::{Duration, Instant};

/// Wall-clock seconds a parse may take, whatever its tokens.
pub const PARSE_SECONDS: u64 = 60;
/// Tokens between looks at the clock.
pub const CHECK_EVERY: u64 = 1 << 16;
/// Tokens in all (every POV-Ray example but two reads within it; tracevines.pov needs more
/// than 30 M here and stops).
pub const MAX_TOKENS: u64 = 20_000_000;
/// Items (objects, declarations, settings) the scene may emit.
pub const MAX_ITEMS: usize = 4_000_000;
/// The longest string the language makes (`concat`, `+`, `str`): beyond it a doubling loop
/// would run out of memory before the token bound ends it.
pub const MAX_STRING: usize = 1 << 20;

/// The clock of one parse.
pub struct Budget {
    started: Instant,
    limit: Duration,
}

impl Default for Budget {
    fn default() -> Self {
        Budget::with_limit(Duration::from_secs(PARSE_SECONDS))
    }
}

impl Budget {
    pub fn with_limit(limit: Duration) -> Self {
        Budget {
            started: Instant::now(),
            limit,
        }
    }

    /// Why the parse must stop after `tokens` tokens and `items` items, if it must.
    pub fn exceeded(&self, tokens: u64, items: usize) -> Option<String> {
        if tokens > MAX_TOKENS {
            return Some(format!(
                "the scene runs for more than {MAX_TOKENS} tokens (an endless #while loop?)"
            ));
        }
        if items > MAX_ITEMS {
            return Some(format!(
                "the scene has emitted more than {MAX_ITEMS} objects and declarations (a runaway loop?)"
            ));
        }
        let spent = self.started.elapsed();
        (spent > self.limit).then(|| {
            format!(
                "the scene has been parsing for more than {} s ({tokens} tokens so far; an endless #while loop?)",
                self.limit.as_secs()
            )
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_bound_stops_the_parse() {
        let b = Budget::default();
        assert_eq!(b.exceeded(1_000_000, 10), None);
        assert!(b.exceeded(MAX_TOKENS + 1, 0).unwrap().contains("tokens"));
        assert!(b.exceeded(0, MAX_ITEMS + 1).unwrap().contains("emitted"));
        let spent = Budget::with_limit(Duration::ZERO);
        std::thread::sleep(Duration::from_millis(2));
        assert!(
            spent
                .exceeded(5, 0)
                .unwrap()
                .contains("parsing for more than")
        );
    }
}
