//! A heartbeat for long computations: the numerical loops call [`beat`] at every unit of work
//! that can take a noticeable time (a harmonic-balance residual and Jacobian, a Newton
//! iteration, a monodromy step block, a force response of the tongue), and the caller that
//! installed a callback with [`Scope::install`] hears from the computation at least that often
//! and can cancel it within one such unit.
//!
//! Why a heartbeat and not more progress callbacks: the progress reports of the exports are
//! per point (a frequency, a branch point, a force response), and a point may take hundreds of
//! milliseconds (H = 25, a monodromy at 1,024 steps, a whole force response of the tongue);
//! a caller in a browser must be able to redraw a progress bar and stop the computation in
//! between (issue 20: "a callback at least every 100 ms of work, cancel within 50 ms").
//! Threading a callback through every numerical routine would put it into every signature;
//! the heartbeat is installed once, per thread, around one export call.
//!
//! Rules:
//! - Without an installed callback [`beat`] returns `true` at the cost of a thread-local read.
//! - The callback decides itself how often it does real work (the wasm binding throttles it to
//!   its 10 ms interval with the JS clock; the core has no clock on wasm32).
//! - Once the callback returns `false` the computation is cancelled: every later [`beat`] of
//!   the scope returns `false` at once (the loops that see it stop, and the functions above
//!   them end with their "cancelled" outcome), and [`cancelled`] tells the caller.
//! - The callback is taken out of its slot while it runs, so a callback that calls back into
//!   the library (another export) neither deadlocks nor recurses into itself.
//! - Scopes nest: installing saves the previous callback and state, and dropping the
//!   [`Scope`] restores them (also on unwinding).

use std::cell::{Cell, RefCell};

type Callback = Box<dyn FnMut() -> bool>;

thread_local! {
    static SLOT: RefCell<Option<Callback>> = const { RefCell::new(None) };
    static CANCELLED: Cell<bool> = const { Cell::new(false) };
}

/// One beat of work done; false if the computation is to stop (cancelled by the callback now or
/// earlier in this scope).
pub fn beat() -> bool {
    if CANCELLED.with(|c| c.get()) {
        return false;
    }
    let Some(mut f) = SLOT.with(|s| s.borrow_mut().take()) else { return true };
    let go = f();
    SLOT.with(|s| {
        let mut s = s.borrow_mut();
        // a nested scope installed by the callback has been dropped by now: the slot is empty
        if s.is_none() {
            *s = Some(f);
        }
    });
    if !go {
        CANCELLED.with(|c| c.set(true));
    }
    go
}

/// True if the callback of the current scope has cancelled the computation.
pub fn cancelled() -> bool {
    CANCELLED.with(|c| c.get())
}

/// An installed callback; dropping it restores the previous one.
pub struct Scope {
    previous: Option<Callback>,
    was_cancelled: bool,
}

impl Scope {
    /// Install `f` for the current thread until the returned scope is dropped.
    pub fn install(f: Callback) -> Scope {
        let previous = SLOT.with(|s| s.borrow_mut().replace(f));
        let was_cancelled = CANCELLED.with(|c| c.replace(false));
        Scope { previous, was_cancelled }
    }
}

impl Drop for Scope {
    fn drop(&mut self) {
        let prev = self.previous.take();
        SLOT.with(|s| *s.borrow_mut() = prev);
        CANCELLED.with(|c| c.set(self.was_cancelled));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::rc::Rc;

    #[test]
    fn without_a_callback_every_beat_goes_on() {
        assert!(beat() && beat() && !cancelled());
    }

    #[test]
    fn a_false_cancels_for_the_rest_of_the_scope_only() {
        let n = Rc::new(Cell::new(0));
        {
            let m = n.clone();
            let _s = Scope::install(Box::new(move || {
                m.set(m.get() + 1);
                m.get() < 3
            }));
            assert!(beat() && beat());
            assert!(!beat() && cancelled());
            // sticky, and the callback is not called again
            assert!(!beat());
            assert_eq!(n.get(), 3);
        }
        assert!(beat() && !cancelled());
    }

    #[test]
    fn scopes_nest_and_a_callback_may_call_back_in() {
        let outer = Rc::new(Cell::new(0));
        let o = outer.clone();
        let _a = Scope::install(Box::new(move || {
            o.set(o.get() + 1);
            // a nested beat from inside the callback sees no callback (it is taken out)
            beat()
        }));
        {
            let _b = Scope::install(Box::new(|| true));
            assert!(beat());
            assert_eq!(outer.get(), 0);
        }
        assert!(beat());
        assert_eq!(outer.get(), 1);
    }
}
