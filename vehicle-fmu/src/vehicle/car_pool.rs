//! Worker threads that step runs of cars side by side, started once per train.
//!
//! The cars of a train couple only through the track inputs, which are fixed over a communication
//! step (paper A3), so contiguous runs of cars can be stepped at the same time. A thread started
//! per step would cost more than the step itself on a small machine (measured on 2 virtual cores:
//! an 8-car step of ≈ 0.7 ms takes ≈ 0.9 ms longer with two freshly spawned threads than on one),
//! so the workers are started when the train is built, poll and then sleep between steps (see
//! `SPIN`) and are joined when the train is dropped — before an FMU's shared library can be
//! unloaded.
//!
//! Every car does the same arithmetic whichever thread runs it, so results do not depend on the
//! number of threads.

use std::sync::atomic::{AtomicU8, Ordering};
use std::sync::{Arc, Condvar, Mutex, MutexGuard};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use super::VehicleError;

/// What a run of cars reports: Newton iterations summed over its cars and its first failure.
pub type RunResult = (usize, Option<VehicleError>);

/// A worker's part of one call: run number `i` of the split. Shared by reference for one call.
type Part<'a> = dyn Fn(usize) -> RunResult + Sync + 'a;

/// How long a worker keeps polling for the next job before it sleeps. Waking a sleeping thread
/// costs tens of microseconds on a virtual machine (an inter-processor interrupt through the
/// hypervisor), as much as a car's step; the gap between two vehicle steps of a coupled run (the
/// bridge's step and the master's work) is a fraction of a millisecond. While polling, a worker
/// yields the core every 64 polls, so that other simulations on a busy machine are not starved:
/// two 3 s windows of the main job run at once with two car threads each took 13.7 and 14.0 s
/// without the yield, 7.4 and 6.3 s with it (6.4 s each with one car thread).
const SPIN: Duration = Duration::from_millis(2);

/// What a worker is handed for one call of [`CarPool::run`]: its run number and the call's
/// part, valid until the worker reports done.
#[derive(Clone, Copy)]
struct Assignment {
    run: usize,
    part: *const Part<'static>,
}

// SAFETY: the part is only called while `CarPool::run`, which holds every borrow it captures,
// waits for the worker to finish.
unsafe impl Send for Assignment {}

/// The start of the items, shared with the workers for one call; each touches its own run only.
struct Items<T>(*mut T);

impl<T> Clone for Items<T> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<T> Copy for Items<T> {}

// SAFETY: the runs are disjoint, and `CarPool::run` requires `T: Send`.
unsafe impl<T: Send> Sync for Items<T> {}

const IDLE: u8 = 0;
const ASSIGNED: u8 = 1;
const DONE: u8 = 2;
const QUIT: u8 = 3;

/// One worker's exchange with the caller: `state` says whose turn it is; the assignment and the
/// result travel under their mutexes, which are never contended (the turn decides who touches
/// them); `sleeping` with `wake` lets an idle worker block instead of polling.
struct Mailbox {
    state: AtomicU8,
    assignment: Mutex<Option<Assignment>>,
    result: Mutex<Option<RunResult>>,
    sleeping: Mutex<bool>,
    wake: Condvar,
}

fn lock<T>(m: &Mutex<T>) -> MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|e| e.into_inner())
}

impl Mailbox {
    /// Hand over a new state (assignment or quit) and wake the worker if it sleeps.
    fn post(&self, state: u8) {
        self.state.store(state, Ordering::SeqCst);
        let sleeping = lock(&self.sleeping);
        if *sleeping {
            self.wake.notify_one();
        }
    }

    /// The worker's wait for an assignment or quit: poll for `SPIN`, then sleep.
    fn next(&self) -> u8 {
        let start = Instant::now();
        let mut polls: u32 = 0;
        loop {
            let s = self.state.load(Ordering::Acquire);
            if s == ASSIGNED || s == QUIT {
                return s;
            }
            polls = polls.wrapping_add(1);
            if !polls.is_multiple_of(64) {
                std::hint::spin_loop();
                continue;
            }
            if start.elapsed() < SPIN {
                // Let other runnable threads have the core (another simulation on a busy machine).
                std::thread::yield_now();
                continue;
            }
            let mut sleeping = lock(&self.sleeping);
            *sleeping = true;
            loop {
                let s = self.state.load(Ordering::SeqCst);
                if s == ASSIGNED || s == QUIT {
                    *sleeping = false;
                    return s;
                }
                sleeping = self.wake.wait(sleeping).unwrap_or_else(|e| e.into_inner());
            }
        }
    }

    /// The caller's wait for the worker's result: poll, yielding the processor now and then.
    fn wait_done(&self) -> RunResult {
        let mut polls: u32 = 0;
        while self.state.load(Ordering::Acquire) != DONE {
            polls = polls.wrapping_add(1);
            if polls.is_multiple_of(64) {
                std::thread::yield_now();
            } else {
                std::hint::spin_loop();
            }
        }
        let result = lock(&self.result).take();
        self.state.store(IDLE, Ordering::Release);
        result.unwrap_or_else(|| {
            (
                0,
                Some(VehicleError::State {
                    reason: "a car thread reported no result".into(),
                }),
            )
        })
    }
}

struct Worker {
    mailbox: Arc<Mailbox>,
    handle: Option<JoinHandle<()>>,
}

/// `threads − 1` workers; the calling thread steps the first run of cars itself.
pub struct CarPool {
    workers: Vec<Worker>,
}

impl std::fmt::Debug for CarPool {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "CarPool({} threads)", self.threads())
    }
}

impl CarPool {
    /// A pool of `threads` threads in all (at least 1: the caller alone). A worker that cannot be
    /// started leaves the pool smaller, which changes the speed only.
    pub fn new(threads: usize) -> Self {
        let mut workers = Vec::new();
        for i in 1..threads.max(1) {
            let mailbox = Arc::new(Mailbox {
                state: AtomicU8::new(IDLE),
                assignment: Mutex::new(None),
                result: Mutex::new(None),
                sleeping: Mutex::new(false),
                wake: Condvar::new(),
            });
            let theirs = mailbox.clone();
            let spawned = std::thread::Builder::new()
                .name(format!("viaduct-cars-{i}"))
                .spawn(move || serve(&theirs));
            match spawned {
                Ok(handle) => workers.push(Worker {
                    mailbox,
                    handle: Some(handle),
                }),
                Err(_) => break,
            }
        }
        Self { workers }
    }

    /// Threads in all, the caller included.
    pub fn threads(&self) -> usize {
        self.workers.len() + 1
    }

    /// Step `cars` in contiguous runs, one per thread, with `job`; the iterations are summed and
    /// the first failure in car order is returned, as if the runs had been stepped in order.
    pub fn run<T: Send>(
        &self,
        cars: &mut [T],
        job: &(dyn Fn(&mut [T]) -> RunResult + Sync),
    ) -> RunResult {
        let threads = self.threads().min(cars.len().max(1));
        if threads == 1 {
            return job(cars);
        }
        let (len, per) = (cars.len(), cars.len().div_ceil(threads));
        let runs = len.div_ceil(per);
        let items = Items(cars.as_mut_ptr());
        let part = move |i: usize| -> RunResult {
            let start = i * per;
            let items = items;
            // SAFETY: run i covers [i·per, min((i+1)·per, len)), inside `cars`, which this call
            // borrows mutably; every run number is given to exactly one thread.
            let run =
                unsafe { std::slice::from_raw_parts_mut(items.0.add(start), per.min(len - start)) };
            job(run)
        };
        let part: &Part<'_> = &part;
        // SAFETY: the lifetime is erased only for the handover; every worker given this pointer
        // has reported done before this function returns (below), so `part` outlives its use.
        let part_ptr: *const Part<'static> =
            unsafe { std::mem::transmute(part as *const Part<'_>) };
        let helpers = &self.workers[..runs - 1];
        for (i, worker) in helpers.iter().enumerate() {
            *lock(&worker.mailbox.assignment) = Some(Assignment {
                run: i + 1,
                part: part_ptr,
            });
            worker.mailbox.post(ASSIGNED);
        }
        // The workers hold borrows of `cars` and `job` until they report, so the caller's own run
        // must not unwind past them: its panic becomes an error after they have finished.
        let mut total = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| part(0)))
            .unwrap_or_else(|_| panicked());
        for worker in helpers {
            let result = worker.mailbox.wait_done();
            total.0 += result.0;
            if total.1.is_none() {
                total.1 = result.1;
            }
        }
        total
    }
}

impl Drop for CarPool {
    fn drop(&mut self) {
        for worker in &self.workers {
            worker.mailbox.post(QUIT);
        }
        for worker in &mut self.workers {
            if let Some(h) = worker.handle.take() {
                let _ = h.join();
            }
        }
    }
}

impl Clone for CarPool {
    /// A pool of its own with as many threads (threads are not shared between trains).
    fn clone(&self) -> Self {
        Self::new(self.threads())
    }
}

/// The report of a run whose step panicked.
fn panicked() -> RunResult {
    (
        0,
        Some(VehicleError::State {
            reason: "a car's step panicked on its thread".into(),
        }),
    )
}

/// A worker's loop: wait for an assignment, run it, report, until told to quit.
fn serve(mailbox: &Mailbox) {
    while mailbox.next() == ASSIGNED {
        let assignment = lock(&mailbox.assignment).take();
        let result = match assignment {
            // SAFETY: see `Assignment`: the part and what it borrows outlive the waiting
            // `CarPool::run`, and its run number is this worker's alone.
            Some(a) => std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| unsafe {
                (*a.part)(a.run)
            }))
            .unwrap_or_else(|_| panicked()),
            None => (
                0,
                Some(VehicleError::State {
                    reason: "a car thread was woken without a run of cars".into(),
                }),
            ),
        };
        *lock(&mailbox.result) = Some(result);
        mailbox.state.store(DONE, Ordering::Release);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Doubles every item and counts it; fails at the first item equal to `bad`.
    fn job(bad: u32) -> impl Fn(&mut [u32]) -> RunResult + Sync {
        move |run: &mut [u32]| {
            for (n, x) in run.iter_mut().enumerate() {
                if *x == bad {
                    let reason = format!("item {bad}");
                    return (n, Some(VehicleError::State { reason }));
                }
                *x *= 2;
            }
            (run.len(), None)
        }
    }

    #[test]
    fn every_item_is_stepped_once_on_any_number_of_threads() {
        for threads in [1, 2, 3, 5, 8] {
            let pool = CarPool::new(threads);
            assert_eq!(pool.threads(), threads);
            for len in [0, 1, 2, 7, 8, 9] {
                let mut items: Vec<u32> = (1..=len).collect();
                // Repeated calls reuse the same workers.
                for round in 0..3 {
                    let (count, err) = pool.run(&mut items, &job(u32::MAX));
                    assert!(err.is_none());
                    assert_eq!(count, len as usize, "{threads} threads, {len} items");
                    let want: Vec<u32> = (1..=len).map(|i| i << (round + 1)).collect();
                    assert_eq!(items, want, "{threads} threads, {len} items, round {round}");
                }
            }
        }
    }

    #[test]
    fn the_first_failure_in_item_order_is_reported() {
        let pool = CarPool::new(3);
        // Items 1..=9 in runs [1,2,3] [4,5,6] [7,8,9]: failures in the second and third runs.
        let mut items: Vec<u32> = (1..=9).collect();
        let fail_5_and_8 = |run: &mut [u32]| -> RunResult {
            match run.iter().find(|&&x| x == 5 || x == 8) {
                Some(&x) => (
                    0,
                    Some(VehicleError::State {
                        reason: format!("item {x}"),
                    }),
                ),
                None => (run.len(), None),
            }
        };
        let (_, err) = pool.run(&mut items, &fail_5_and_8);
        assert!(matches!(err, Some(VehicleError::State { reason }) if reason == "item 5"));
    }

    #[test]
    fn a_panicking_run_becomes_an_error_and_the_pool_stays_usable() {
        let pool = CarPool::new(2);
        for panicking in [1_u32, 8] {
            // Item 1 is in the caller's run, item 8 in the worker's.
            let mut items: Vec<u32> = (1..=8).collect();
            let boom = move |run: &mut [u32]| -> RunResult {
                if run.contains(&panicking) {
                    panic!("a car step that panics");
                }
                (run.len(), None)
            };
            let (_, err) = pool.run(&mut items, &boom);
            assert!(
                matches!(&err, Some(VehicleError::State { reason }) if reason.contains("panicked")),
                "{err:?}"
            );
            let (count, err) = pool.run(&mut items, &job(u32::MAX));
            assert!(err.is_none() && count == 8);
        }
    }

    #[test]
    fn a_worker_that_slept_is_woken() {
        let pool = CarPool::new(2);
        let mut items: Vec<u32> = (1..=4).collect();
        pool.run(&mut items, &job(u32::MAX));
        // Longer than the polling time: the worker is asleep on its condition variable.
        std::thread::sleep(SPIN * 3);
        let (count, err) = pool.run(&mut items, &job(u32::MAX));
        assert!(err.is_none() && count == 4);
        assert_eq!(items, vec![4, 8, 12, 16]);
    }
}
