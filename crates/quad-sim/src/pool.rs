//! The batch's own rayon thread pool, rebuilt after `fork` (SB3's subprocess vector envs fork
//! the interpreter; a pool inherited across `fork` has no threads and would hang).
//!
//! Work runs on `num_threads` threads of which the calling thread is one: the pool holds
//! `num_threads - 1` workers. A pool of `num_threads` workers with the caller blocked beside
//! them puts three busy threads on two cores while the workers spin down after each step, at
//! the moment the caller goes back to Python.
//!
//! Between runs each worker stays awake for [`STAY_AWAKE`], so that the next run finds it
//! running: a worker that rayon has put to sleep wakes later than the caller comes back from
//! Python between steps.

use rayon::{ThreadPool, ThreadPoolBuilder};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

/// How long a worker spins after a run, waiting for the next, before it goes back to rayon
/// (which parks it soon after). The cost is bounded: at most this much of a core per run,
/// and only when the caller comes back later than that.
pub const STAY_AWAKE: Duration = Duration::from_micros(200);

/// Work over consecutive instances that splits in two at an instance index.
pub trait Split: Sized + Send {
    /// Number of instances.
    fn len(&self) -> usize;
    /// No instances.
    fn is_empty(&self) -> bool {
        self.len() == 0
    }
    /// The first `mid` instances and the rest; `mid` is a multiple of the `unit` given to
    /// [`Pool::run`] and less than `len`.
    fn split_at(self, mid: usize) -> (Self, Self);
}

/// A thread pool with a settable size that survives `fork`.
pub struct Pool {
    pool: Option<ThreadPool>,
    requested: usize,
    /// `requested` resolved against the cores this process may use, once per setting:
    /// `available_parallelism` reads cgroup and affinity files on Linux, far too slow for
    /// every step.
    threads: usize,
    /// [`forks`] when the pool was started.
    forks: usize,
    /// Counts runs; a worker staying awake stops as soon as it changes.
    runs: Arc<AtomicUsize>,
    /// Workers staying awake now (observed by the tests).
    awake: Arc<AtomicUsize>,
}

impl Pool {
    /// Work on `num_threads` threads, the caller included; `0` means one per core. A count
    /// above the cores this process may use is capped to them: more threads than cores only
    /// take turns on them, and spinning workers would slow every other thread.
    pub fn new(num_threads: usize) -> Self {
        Self {
            pool: None,
            requested: num_threads,
            threads: resolve(num_threads),
            forks: forks(),
            runs: Arc::default(),
            awake: Arc::default(),
        }
    }

    /// Number of threads the work runs on, the calling thread included: the count asked
    /// for, capped at the cores this process may use (see [`Pool::new`]).
    pub fn num_threads(&self) -> usize {
        self.threads
    }

    /// The count last asked for (`0` = one per core), before the cap.
    pub fn requested_threads(&self) -> usize {
        self.requested
    }

    /// Changes the number of threads (`0` = one per core); takes effect on the next call.
    pub fn set_num_threads(&mut self, num_threads: usize) {
        let threads = resolve(num_threads);
        self.requested = num_threads;
        if threads != self.threads {
            self.threads = threads;
            self.pool = None;
        }
    }

    /// Forgets a pool inherited across `fork` and resolves the thread count again.
    fn after_fork(&mut self) {
        let now = forks();
        if now != self.forks {
            // After fork the old pool's threads are gone; dropping it would wait on them.
            if let Some(p) = self.pool.take() {
                std::mem::forget(p);
            }
            self.forks = now;
            // The child may run under another affinity mask.
            self.threads = resolve(self.requested);
        }
    }

    fn workers(&mut self) -> &ThreadPool {
        let n = self.num_threads().max(2) - 1;
        self.pool.get_or_insert_with(|| {
            ThreadPoolBuilder::new()
                .num_threads(n)
                .thread_name(|i| format!("quad-sim-{i}"))
                .build()
                .expect("failed to start the simulator's thread pool")
        })
    }

    /// Runs `f(first_instance, part)` over consecutive parts of `work` of whole multiples of
    /// `unit` instances, on up to `num_threads` threads: the calling thread and the workers
    /// take parts from the two ends of a shared queue until none is left, so a thread that
    /// starts late (a worker waking up, a core busy with something else) takes fewer. Returns
    /// the error of the first failing part, if any.
    ///
    /// Which thread runs which part varies; callers keep results independent of it by
    /// making every instance's work independent of the part it falls in.
    pub fn run<W: Split, E: Send>(
        &mut self,
        work: W,
        unit: usize,
        f: &(impl Fn(usize, W) -> Result<(), E> + Sync),
    ) -> Result<(), E> {
        self.after_fork();
        let unit = unit.max(1);
        let n = work.len();
        let units = n.div_ceil(unit);
        let threads = self.num_threads().min(units);
        if threads <= 1 {
            return f(0, work);
        }
        // About eight parts per thread: few enough that the queue's lock costs nothing next
        // to a part, enough to even out a late start and the end (with four, the caller
        // spent a tenth of a 2-thread VectorEnv step at N = 4096 waiting for the worker's
        // last part; with eight, about 7%).
        let grain = units.div_ceil(8 * threads) * unit;
        let queue = Mutex::new((0usize, Some(work)));
        // The error of the lowest failing part, so the reported error does not depend on
        // which thread finished first.
        let first_err: Mutex<Option<(usize, E)>> = Mutex::new(None);
        // The caller takes parts from the front, the workers from the back: each thread
        // meets mostly the same instances step after step, which stay in its core's cache.
        let take = |front: bool| {
            let mut q = queue.lock().unwrap_or_else(|p| p.into_inner());
            let start = q.0;
            let rest = q.1.take().filter(|w| !w.is_empty())?;
            let m = rest.len();
            // Cuts fall on multiples of `unit` from the front (only those `split_at` takes);
            // a remainder of at most a grain and a unit goes whole.
            let cut = if front {
                grain
            } else {
                (m.saturating_sub(grain) / unit) * unit
            };
            if m <= grain || cut == 0 {
                return Some((start, rest));
            }
            let (head, tail) = rest.split_at(cut);
            if front {
                *q = (start + cut, Some(tail));
                Some((start, head))
            } else {
                *q = (start, Some(head));
                Some((start + cut, tail))
            }
        };
        let drain = |front: bool| {
            while let Some((start, part)) = take(front) {
                if let Err(e) = f(start, part) {
                    let mut g = first_err.lock().unwrap_or_else(|p| p.into_inner());
                    if g.as_ref().map_or(true, |(s, _)| start < *s) {
                        *g = Some((start, e));
                    }
                }
            }
        };
        let run = self.runs.fetch_add(1, Ordering::Relaxed) + 1;
        let (drain, done) = (&drain, &AtomicUsize::new(0));
        self.workers().in_place_scope(|s| {
            for _ in 1..threads {
                s.spawn(move |_| {
                    drain(false);
                    done.fetch_add(1, Ordering::Release);
                });
            }
            drain(true);
            // Spin while the workers finish their last parts (one part at most each), rather
            // than sleep on the scope's latch: a futex wake-up costs more than a part.
            while done.load(Ordering::Acquire) < threads - 1 {
                std::hint::spin_loop();
            }
        });
        self.stay_awake(run, threads - 1);
        match first_err.into_inner().unwrap_or_else(|p| p.into_inner()) {
            Some((_, e)) => Err(e),
            None => Ok(()),
        }
    }
}

static FORKS: AtomicUsize = AtomicUsize::new(0);

/// How many times this process is a `fork` child of a process that used a pool: a counter
/// bumped by a `pthread_atfork` handler, read without a system call (`getpid` is one).
fn forks() -> usize {
    static HANDLER: std::sync::Once = std::sync::Once::new();
    HANDLER.call_once(|| {
        #[cfg(unix)]
        {
            extern "C" fn child() {
                FORKS.fetch_add(1, Ordering::Relaxed);
            }
            // SAFETY: registers a handler that only touches an atomic, which is
            // async-signal-safe as `fork` requires.
            unsafe { libc::pthread_atfork(None, None, Some(child)) };
        }
    });
    FORKS.load(Ordering::Relaxed)
}

/// Cores this process may use (its affinity mask and cgroup quota), at least one.
pub fn available_cores() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}

/// Threads for a requested count: `0` = every available core, others capped at them.
fn resolve(requested: usize) -> usize {
    let cores = available_cores();
    if requested == 0 {
        cores
    } else {
        requested.min(cores)
    }
}

impl Pool {
    /// Keeps `workers` workers busy until the run after `run` starts or [`STAY_AWAKE`]
    /// passes. The next run's parts queue behind these jobs and are taken as soon as they end.
    fn stay_awake(&mut self, run: usize, workers: usize) {
        for _ in 0..workers {
            let (runs, awake) = (Arc::clone(&self.runs), Arc::clone(&self.awake));
            self.workers().spawn(move || {
                awake.fetch_add(1, Ordering::Relaxed);
                let t = Instant::now();
                while runs.load(Ordering::Relaxed) == run && t.elapsed() < STAY_AWAKE {
                    std::hint::spin_loop();
                }
                awake.fetch_sub(1, Ordering::Relaxed);
            });
        }
    }
}

impl std::fmt::Debug for Pool {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Pool({} threads)", self.num_threads())
    }
}

#[cfg(test)]
mod tests {
    use super::{Pool, Split};
    use std::sync::atomic::AtomicUsize;

    struct Range(std::ops::Range<usize>);

    impl Split for Range {
        fn len(&self) -> usize {
            self.0.len()
        }
        fn split_at(self, mid: usize) -> (Self, Self) {
            // The contract of `Split`, which the env's group rows rely on.
            assert!(
                mid % 8 == 0 && mid < self.0.len(),
                "split at {mid} of {:?}",
                self.0
            );
            let m = self.0.start + mid;
            (Range(self.0.start..m), Range(m..self.0.end))
        }
    }

    #[test]
    fn parts_cover_every_instance_once_on_whole_units() {
        for threads in 1..=4 {
            for n in [1, 7, 8, 9, 64, 100, 300] {
                let seen = std::sync::Mutex::new(Vec::new());
                let mut pool = Pool::new(threads);
                pool.run(Range(0..n), 8, &|start, r: Range| {
                    assert_eq!(start, r.0.start);
                    assert!(start % 8 == 0, "part starts on a unit boundary");
                    seen.lock().unwrap().extend(r.0);
                    Ok::<(), ()>(())
                })
                .unwrap();
                let mut seen = seen.into_inner().unwrap();
                seen.sort_unstable();
                assert_eq!(seen, (0..n).collect::<Vec<_>>(), "threads {threads}, n {n}");
            }
        }
    }

    /// Waits up to a second for `cond`.
    fn eventually(cond: impl Fn() -> bool) -> bool {
        let t = std::time::Instant::now();
        while !cond() {
            if t.elapsed() > std::time::Duration::from_secs(1) {
                return false;
            }
            std::thread::yield_now();
        }
        true
    }

    #[test]
    fn workers_stay_awake_between_runs_but_not_for_long() {
        use std::sync::atomic::Ordering::Relaxed;
        let mut pool = Pool::new(2);
        let ok = |_: usize, _: Range| Ok::<(), ()>(());
        pool.run(Range(0..64), 8, &ok).unwrap();
        // The worker spins after the run (it may already have stopped on a slow machine) and
        // stops by itself soon after STAY_AWAKE.
        assert!(pool.awake.load(Relaxed) <= 1);
        assert!(eventually(|| pool.awake.load(Relaxed) == 0));
        // Back to back, every run still covers its work (the next run's parts queue behind
        // the spinning job).
        let count = AtomicUsize::new(0);
        for _ in 0..100 {
            pool.run(Range(0..64), 8, &|_, r: Range| {
                count.fetch_add(r.0.len(), Relaxed);
                Ok::<(), ()>(())
            })
            .unwrap();
        }
        assert_eq!(count.load(Relaxed), 6400);
        // One thread: no workers, nothing spins.
        let mut single = Pool::new(1);
        single.run(Range(0..64), 8, &ok).unwrap();
        assert_eq!(single.awake.load(Relaxed), 0);
    }

    #[test]
    fn the_thread_count_is_resolved_once_and_capped_at_the_cores() {
        let cores = super::available_cores();
        let mut pool = Pool::new(0);
        assert_eq!(pool.num_threads(), cores);
        pool.set_num_threads(10_000);
        assert_eq!(pool.num_threads(), cores, "capped");
        assert_eq!(pool.requested_threads(), 10_000);
        pool.set_num_threads(1);
        assert_eq!(pool.num_threads(), 1);
        assert_eq!(Pool::new(usize::MAX).num_threads(), cores);
        // A huge request starts no more workers than cores.
        let mut big = Pool::new(100_000);
        big.run(Range(0..64), 8, &|_, _r: Range| Ok::<(), ()>(()))
            .unwrap();
        assert_eq!(big.workers().current_num_threads(), cores.max(2) - 1);
    }

    #[test]
    fn the_lowest_failing_part_is_reported() {
        let mut pool = Pool::new(4);
        let r = pool.run(Range(0..64), 8, &|start, _r: Range| {
            if start >= 16 {
                Err(start)
            } else {
                Ok(())
            }
        });
        assert_eq!(r, Err(16));
    }
}
