//! POV-Ray arrays as the language holds them: shared until written (a value names an array
//! by `Rc`, so reading `A[i]` or passing `A` to a macro copies nothing; `#declare A[i] = v`
//! copies the elements only when another value still shares them), and counted, so that a
//! scene cannot grow them past memory before the step budget ends it.
//!
//! Two budgets, per thread (the interpreter and its values live on one thread):
//! - the bytes every live array holds ([`MAX_LIVE_BYTES`]): its slots and what was stored
//!   in them (strings, vectors, arrays), counted when made, copied and written, and given
//!   back when an array is dropped;
//! - the elements made or copied in one run ([`MAX_ELEMENTS_MADE`]): copying a large array
//!   on every turn of a loop is work the token count does not see.

use super::expr::Val;
use std::cell::Cell;
use std::rc::Rc;

/// The most bytes all live arrays may hold (their slots and what is stored in them).
pub const MAX_LIVE_BYTES: usize = 1 << 30;

/// The most array elements one run may make or copy.
pub const MAX_ELEMENTS_MADE: u64 = 1 << 30;

thread_local! {
    /// (bytes held by live arrays, elements made or copied since the run began).
    static COUNTS: Cell<(usize, u64)> = const { Cell::new((0, 0)) };
}

/// Starts a run's count of elements made (live bytes stay: they are given back as arrays
/// drop).
pub fn start_run() {
    COUNTS.with(|c| c.set((c.get().0, 0)));
}

fn add(bytes: usize, elements: usize) {
    COUNTS.with(|c| {
        let (b, e) = c.get();
        c.set((b.saturating_add(bytes), e.saturating_add(elements as u64)));
    });
}

fn give_back(bytes: usize) {
    COUNTS.with(|c| {
        let (b, e) = c.get();
        c.set((b.saturating_sub(bytes), e));
    });
}

/// Whether `more` bytes in `elements` new elements fit both budgets; the error says which
/// does not.
pub fn fits(more: usize, elements: usize) -> Result<(), String> {
    let (bytes, made) = COUNTS.with(|c| c.get());
    if bytes.saturating_add(more) > MAX_LIVE_BYTES {
        return Err(format!(
            "the scene's arrays would hold more than {} MiB",
            MAX_LIVE_BYTES >> 20
        ));
    }
    if made.saturating_add(elements as u64) > MAX_ELEMENTS_MADE {
        return Err(format!(
            "the scene makes or copies more than {MAX_ELEMENTS_MADE} array elements in all"
        ));
    }
    Ok(())
}

/// The heap bytes a value holds (an array's: all it holds; an array held by `Rc` in
/// several places is counted in each: more than it costs, never less).
pub fn weight(v: &Val) -> usize {
    match v {
        Val::V(c) => c.len() * size_of::<f64>(),
        Val::S(s) => s.len(),
        Val::Arr(a) => a.weight,
        Val::Decl { name, .. } => name.len(),
        _ => 0,
    }
}

/// The bytes `n` empty slots take.
pub fn slots_bytes(n: usize) -> usize {
    n.saturating_mul(size_of::<Option<Val>>())
}

pub struct Array {
    pub dims: Vec<usize>,
    data: Vec<Option<Val>>,
    /// The bytes this array holds (its slots and their values' weights), as counted.
    weight: usize,
}

impl Array {
    /// An array of `dims` with `data` in its first slots (the rest unset); the caller
    /// checked [`fits`] for [`slots_bytes`] of the product of `dims`.
    pub fn new(dims: Vec<usize>, values: Vec<Val>) -> Array {
        let total: usize = dims.iter().product();
        let mut held = slots_bytes(total);
        let mut data = Vec::with_capacity(total);
        for v in values {
            held += weight(&v);
            data.push(Some(v));
        }
        data.resize(total, None);
        add(held, total);
        Array {
            dims,
            data,
            weight: held,
        }
    }

    fn offset(&self, idx: &[usize]) -> Option<usize> {
        if idx.len() != self.dims.len() {
            return None;
        }
        let mut o = 0;
        for (i, d) in idx.iter().zip(&self.dims) {
            if i >= d {
                return None;
            }
            o = o * d + i;
        }
        Some(o)
    }

    pub fn get(&self, idx: &[usize]) -> Option<&Option<Val>> {
        self.offset(idx).map(|o| &self.data[o])
    }

    /// Sets element `idx` to `v`: `Ok(false)` when `idx` is outside the array, an error
    /// when the budgets would be exceeded (nothing changed then).
    pub fn set(&mut self, idx: &[usize], v: Val) -> Result<bool, String> {
        let Some(o) = self.offset(idx) else {
            return Ok(false);
        };
        let new = weight(&v);
        let old = self.data[o].as_ref().map_or(0, weight);
        if new > old {
            fits(new - old, 0)?;
            add(new - old, 0);
        } else {
            give_back(old - new);
        }
        self.weight = self.weight - old + new;
        self.data[o] = Some(v);
        Ok(true)
    }
}

/// Sets element `idx` of the array `a` names to `v`, copying the array first when another
/// value shares it; as [`Array::set`].
pub fn set(a: &mut Rc<Array>, idx: &[usize], v: Val) -> Result<bool, String> {
    if Rc::get_mut(a).is_none() {
        fits(a.weight, a.data.len())?;
    }
    Rc::make_mut(a).set(idx, v)
}

/// The copy `Rc::make_mut` makes of a shared array before writing it.
impl Clone for Array {
    fn clone(&self) -> Array {
        add(self.weight, self.data.len());
        Array {
            dims: self.dims.clone(),
            data: self.data.clone(),
            weight: self.weight,
        }
    }
}

impl Drop for Array {
    fn drop(&mut self) {
        give_back(self.weight);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn live() -> usize {
        COUNTS.with(|c| c.get().0)
    }

    #[test]
    fn arrays_count_what_they_hold_and_give_it_back() {
        let before = live();
        let mut a = Array::new(vec![4], vec![Val::F(1.0)]);
        assert_eq!(live() - before, slots_bytes(4));
        assert!(a.set(&[2], Val::S("x".repeat(1000))).unwrap());
        assert_eq!(live() - before, slots_bytes(4) + 1000);
        let copy = a.clone();
        assert_eq!(live() - before, 2 * (slots_bytes(4) + 1000));
        drop(copy);
        // Overwriting gives the old value's bytes back.
        assert!(a.set(&[2], Val::F(0.0)).unwrap());
        assert_eq!(live() - before, slots_bytes(4));
        assert!(!a.set(&[4], Val::F(0.0)).unwrap(), "outside the array");
        drop(a);
        assert_eq!(live(), before);
    }

    #[test]
    fn budgets_refuse_what_would_exceed_them() {
        assert!(fits(1000, 10).is_ok());
        let err = fits(MAX_LIVE_BYTES + 1, 0).unwrap_err();
        assert!(err.contains("1024 MiB"), "{err}");
        let err = fits(0, MAX_ELEMENTS_MADE as usize + 1).unwrap_err();
        assert!(err.contains("array elements"), "{err}");
    }
}
