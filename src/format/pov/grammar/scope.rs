//! The interpreter's scopes: identifier → value maps with a fast hash.
//!
//! Every word the interpreter reads is looked up (a macro's name expands where it stands),
//! through every scope from the innermost out: with std's SipHash that lookup was most of
//! the time a loop-heavy scene spends parsing. Names are short and come from the scene, not
//! from an adversary that could pick colliding keys to slow a map down on purpose beyond
//! what the token and time bounds already stop, so a multiply–rotate hash (as rustc's own
//! Fx hash) suffices.

use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};

/// One scope: names to values.
pub type Scope<V> = HashMap<String, V, BuildHasherDefault<NameHasher>>;

/// A word-at-a-time multiply–rotate hash.
#[derive(Clone, Copy, Default)]
pub struct NameHasher(u64);

const SEED: u64 = 0x51_7c_c1_b7_27_22_0a_95;

impl NameHasher {
    #[inline]
    fn add(&mut self, word: u64) {
        self.0 = (self.0.rotate_left(5) ^ word).wrapping_mul(SEED);
    }
}

impl Hasher for NameHasher {
    #[inline]
    fn write(&mut self, bytes: &[u8]) {
        let mut chunks = bytes.chunks_exact(8);
        for c in &mut chunks {
            self.add(u64::from_le_bytes(c.try_into().unwrap()));
        }
        let rest = chunks.remainder();
        if !rest.is_empty() {
            let mut last = [0u8; 8];
            last[..rest.len()].copy_from_slice(rest);
            self.add(u64::from_le_bytes(last));
        }
    }

    #[inline]
    fn write_u8(&mut self, b: u8) {
        self.add(b as u64);
    }

    #[inline]
    fn write_usize(&mut self, n: usize) {
        self.add(n as u64);
    }

    #[inline]
    fn finish(&self) -> u64 {
        self.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_that_share_a_prefix_stay_apart() {
        let mut s: Scope<u32> = Scope::default();
        for (k, n) in ["A", "AB", "ABCDEFGH", "ABCDEFGHI", "ABCDEFGHJ", "a", ""]
            .iter()
            .enumerate()
        {
            s.insert(n.to_string(), k as u32);
        }
        assert_eq!(s.len(), 7);
        assert_eq!(s.get("ABCDEFGHJ"), Some(&4));
        assert_eq!(s.get("ABCDEFGH"), Some(&2));
        assert_eq!(s.get("B"), None);
    }
}
