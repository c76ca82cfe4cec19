//! Worker threads that step the cars of a train side by side, started once per train.
//!
//! The cars of a train couple only through the track inputs, which are fixed over a communication
//! step (paper A3), so they can be stepped at the same time; each thread takes the next car not
//! yet stepped. A thread started per step would cost more than the step itself on a small machine
//! (measured on 2 virtual cores: an 8-car step of ≈ 0.7 ms takes ≈ 0.9 ms longer with two freshly
//! spawned threads than on one), so the workers are started when the train is built, poll and then sleep between steps (see
//! `SPIN`) and are joined when the train is dropped — before an FMU's shared library can be
//! unloaded.
//!
//! Every car does the same arithmetic whichever thread runs it, so results do not depend on the
//! number of threads.

use std::sync::atomic::{AtomicBool, AtomicU8, AtomicUsize, Ordering};
use std::sync::{Arc, Condvar, Mutex, MutexGuard};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use super::VehicleError;

/// What a run of cars reports: Newton iterations summed over its cars and its first failure.
pub type RunResult = (usize, Option<VehicleError>);

/// What a thread reports for its share of one call: Newton iterations summed over the cars it
/// stepped and its failure with the car's index.
type PartResult = (usize, Option<(usize, VehicleError)>);

/// A thread's share of one call (the argument is its thread number, 0 for the caller). Shared by
/// reference for one call.
type Part<'a> = dyn Fn(usize) -> PartResult + Sync + 'a;

/// How long a worker keeps polling for the next job before it sleeps. Waking a sleeping thread
/// costs tens of microseconds on a virtual machine (an inter-processor interrupt through the
/// hypervisor), as much as a car's step; the gap between two vehicle steps of a coupled run (the
/// bridge's step and the master's work) is a fraction of a millisecond. While polling, a worker
/// yields the core every 64 polls, so that other simulations on a busy machine are not starved:
/// two 3 s windows of the main job run at once with two car threads each took 13.7 and 14.0 s
/// without the yield, 7.4 and 6.3 s with it (6.4 s each with one car thread).
const SPIN: Duration = Duration::from_millis(2);

/// What a worker is handed for one call of [`CarPool::run`]: its thread number and the call's
/// part, valid until the worker reports done.
#[derive(Clone, Copy)]
struct Assignment {
    thread: usize,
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

impl<T> Items<T> {
    /// The address of item `i` (a method, so that a closure captures the whole `Items`).
    fn at(&self, i: usize) -> *mut T {
        self.0.wrapping_add(i)
    }
}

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
    result: Mutex<Option<PartResult>>,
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
    fn wait_done(&self) -> PartResult {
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
            let reason = "a car thread reported no result".into();
            (0, Some((usize::MAX, VehicleError::State { reason })))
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

    /// Step every car with `job`, the cars handed out one at a time to whichever thread is free
    /// (cars of one train differ in their Newton iterations, so fixed runs leave a thread
    /// waiting); the iterations are summed and the first failure in car order is returned, as if
    /// the cars had been stepped in order.
    pub fn run<T: Send>(
        &self,
        cars: &mut [T],
        job: &(dyn Fn(&mut T) -> RunResult + Sync),
    ) -> RunResult {
        let len = cars.len();
        let threads = self.threads().min(len.max(1));
        if threads == 1 {
            let mut total = 0;
            for car in cars.iter_mut() {
                let (it, err) = job(car);
                total += it;
                if err.is_some() {
                    return (total, err);
                }
            }
            return (total, None);
        }
        let items = Items(cars.as_mut_ptr());
        let next = AtomicUsize::new(0);
        // Set at the first failure: the remaining cars are not stepped (the step is rolled back).
        let failed = AtomicBool::new(false);
        let part = |_thread: usize| -> PartResult {
            let mut done = (0, None);
            while !failed.load(Ordering::Relaxed) {
                let i = next.fetch_add(1, Ordering::Relaxed);
                if i >= len {
                    break;
                }
                // SAFETY: `i < len` indexes `cars`, which this call borrows mutably, and every
                // index is handed out exactly once by the counter.
                let car = unsafe { &mut *items.at(i) };
                let (it, err) = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| job(car)))
                    .unwrap_or_else(|_| panicked());
                done.0 += it;
                if let Some(e) = err {
                    failed.store(true, Ordering::Relaxed);
                    done.1 = Some((i, e));
                    break;
                }
            }
            done
        };
        let part: &Part<'_> = &part;
        // SAFETY: the lifetime is erased only for the handover; every worker given this pointer
        // has reported done before this function returns (below), so `part` outlives its use.
        let part_ptr: *const Part<'static> =
            unsafe { std::mem::transmute(part as *const Part<'_>) };
        let helpers = &self.workers[..threads - 1];
        for (i, worker) in helpers.iter().enumerate() {
            *lock(&worker.mailbox.assignment) = Some(Assignment {
                thread: i + 1,
                part: part_ptr,
            });
            worker.mailbox.post(ASSIGNED);
        }
        // The workers hold borrows of `cars` and `job` until they report, so the caller's own part
        // must not unwind past them: its panic becomes an error after they have finished.
        let mut total = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| part(0)))
            .unwrap_or_else(|_| panicked_part());
        for worker in helpers {
            let (it, err) = worker.mailbox.wait_done();
            total.0 += it;
            total.1 = first_in_order(total.1, err);
        }
        (total.0, total.1.map(|(_, e)| e))
    }
}

/// Of two failures, the one of the earlier car.
fn first_in_order(
    a: Option<(usize, VehicleError)>,
    b: Option<(usize, VehicleError)>,
) -> Option<(usize, VehicleError)> {
    match (a, b) {
        (Some(a), Some(b)) => Some(if b.0 < a.0 { b } else { a }),
        (a, b) => a.or(b),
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

/// The report of a car whose step panicked.
fn panicked() -> RunResult {
    let reason = "a car's step panicked on its thread".into();
    (0, Some(VehicleError::State { reason }))
}

/// The report of a thread whose share panicked outside a car's step (after every car's).
fn panicked_part() -> PartResult {
    let reason = "a car thread panicked".into();
    (0, Some((usize::MAX, VehicleError::State { reason })))
}

/// A worker's loop: wait for an assignment, run it, report, until told to quit.
fn serve(mailbox: &Mailbox) {
    while mailbox.next() == ASSIGNED {
        let assignment = lock(&mailbox.assignment).take();
        let result = match assignment {
            // SAFETY: see `Assignment`: the part and what it borrows outlive the waiting
            // `CarPool::run`, and its run number is this worker's alone.
            Some(a) => std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| unsafe {
                (*a.part)(a.thread)
            }))
            .unwrap_or_else(|_| panicked_part()),
            None => {
                let reason = "a car thread was woken without cars to step".into();
                (0, Some((usize::MAX, VehicleError::State { reason })))
            }
        };
        *lock(&mailbox.result) = Some(result);
        mailbox.state.store(DONE, Ordering::Release);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Doubles an item and counts it; fails at an item equal to `bad`.
    fn job(bad: u32) -> impl Fn(&mut u32) -> RunResult + Sync {
        move |x: &mut u32| {
            if *x == bad {
                let reason = format!("item {bad}");
                return (0, Some(VehicleError::State { reason }));
            }
            *x *= 2;
            (1, None)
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
        for threads in [1, 2, 3] {
            let pool = CarPool::new(threads);
            // Items 5 and 8 fail; a slow item 4 lets another thread reach item 8 first.
            let mut items: Vec<u32> = (1..=9).collect();
            let fail_5_and_8 = |x: &mut u32| -> RunResult {
                if *x == 4 {
                    std::thread::sleep(Duration::from_millis(20));
                }
                if *x == 5 || *x == 8 {
                    let reason = format!("item {x}");
                    return (0, Some(VehicleError::State { reason }));
                }
                (1, None)
            };
            let (_, err) = pool.run(&mut items, &fail_5_and_8);
            assert!(
                matches!(&err, Some(VehicleError::State { reason }) if reason == "item 5"),
                "{threads} threads: {err:?}"
            );
        }
    }

    #[test]
    fn a_panicking_item_becomes_an_error_and_the_pool_stays_usable() {
        let pool = CarPool::new(2);
        for panicking in [1_u32, 8] {
            let mut items: Vec<u32> = (1..=8).collect();
            let boom = move |x: &mut u32| -> RunResult {
                if *x == panicking {
                    panic!("a car step that panics");
                }
                (1, None)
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
