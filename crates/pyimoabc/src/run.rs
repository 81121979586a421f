//! Running Rust work without the GIL and still answering Ctrl-C.
//!
//! Pure-Rust runs (planning, optimising a built-in problem) go to a scoped worker thread
//! while the calling thread waits with the GIL released; every [`POLL`] it re-attaches
//! briefly and calls `check_signals()`. On Ctrl-C it raises the cancel flag, which the run's
//! observer reads at the end of the current cycle, waits for the worker, and raises
//! KeyboardInterrupt. This works whatever thread pool the run uses (the calling thread
//! is the main thread, the only one where Python delivers signals).

use crate::errors::panic_error;
use pyo3::prelude::*;
use pyo3::types::PyBool;
use std::ops::ControlFlow;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Condvar, Mutex};
use std::time::Duration;

/// How often the waiting thread checks for signals.
pub const POLL: Duration = Duration::from_millis(20);

/// Runs `work` on a worker thread with the GIL released; `work` gets a cancel flag that
/// is set when a signal handler raised (Ctrl-C). Returns the handler's exception (the
/// KeyboardInterrupt) after the work stopped, the work's result otherwise.
pub fn interruptible<T: Send>(
    py: Python<'_>,
    work: impl FnOnce(&AtomicBool) -> T + Send,
) -> PyResult<T> {
    let cancel = AtomicBool::new(false);
    let done = (Mutex::new(false), Condvar::new());
    let mut interrupt: Option<PyErr> = None;
    let joined = std::thread::scope(|s| {
        let (cancel, done) = (&cancel, &done);
        let handle = s.spawn(move || {
            // Signal completion even if `work` panics (the panic is re-raised by join).
            struct Finish<'a>(&'a (Mutex<bool>, Condvar));
            impl Drop for Finish<'_> {
                fn drop(&mut self) {
                    *self.0 .0.lock().unwrap_or_else(|e| e.into_inner()) = true;
                    self.0 .1.notify_all();
                }
            }
            let _finish = Finish(done);
            work(cancel)
        });
        loop {
            let finished = py.detach(|| {
                let guard = done.0.lock().unwrap_or_else(|e| e.into_inner());
                let (guard, _) = done
                    .1
                    .wait_timeout_while(guard, POLL, |d| !*d)
                    .unwrap_or_else(|e| e.into_inner());
                *guard
            });
            if finished {
                break;
            }
            if interrupt.is_none() {
                if let Err(e) = py.check_signals() {
                    cancel.store(true, Ordering::SeqCst);
                    interrupt = Some(e);
                }
            }
        }
        py.detach(|| handle.join())
    });
    let out = joined.map_err(panic_error)?;
    match interrupt {
        Some(e) => Err(e),
        None => Ok(out),
    }
}

/// Whether the cancel flag is set.
pub fn cancelled(flag: &AtomicBool) -> bool {
    flag.load(Ordering::SeqCst)
}

/// Whether a callback's return value lets the run go on: anything but `False` does (None,
/// what a function without `return` gives, goes on).
pub fn goes_on(returned: &Bound<'_, PyAny>) -> PyResult<bool> {
    Ok(!returned.is_instance_of::<PyBool>() || returned.extract::<bool>()?)
}

/// What showing a cycle to the user means for the run: Continue when `outcome` is
/// `Ok(true)`; Break when it is `Ok(false)` (the callback returned False) or an error (the
/// callback raised; the exception is kept in `failure` and re-raised after the run).
pub fn callback_flow(outcome: PyResult<bool>, failure: &mut Option<PyErr>) -> ControlFlow<()> {
    match outcome {
        Ok(true) => ControlFlow::Continue(()),
        Ok(false) => ControlFlow::Break(()),
        Err(e) => {
            *failure = Some(e);
            ControlFlow::Break(())
        }
    }
}

/// Why a run stopped, as the Python results say it: "cycles", "evaluations" or
/// "observer" (a callback asked to stop).
pub fn stop_reason(r: imoabc_core::StopReason) -> String {
    match r {
        imoabc_core::StopReason::Cycles => "cycles",
        imoabc_core::StopReason::Evaluations => "evaluations",
        imoabc_core::StopReason::Observer => "observer",
    }
    .to_string()
}
