//! The batch's own rayon thread pool, rebuilt after `fork` (SB3's subprocess vector envs fork
//! the interpreter; a pool inherited across `fork` has no threads and would hang).

use rayon::{ThreadPool, ThreadPoolBuilder};

/// A thread pool with a settable size that survives `fork`.
pub struct Pool {
    pool: Option<ThreadPool>,
    requested: usize,
    pid: u32,
}

impl Pool {
    /// A pool of `num_threads` workers; `0` means one per core.
    pub fn new(num_threads: usize) -> Self {
        Self {
            pool: None,
            requested: num_threads,
            pid: std::process::id(),
        }
    }

    /// Number of worker threads the pool runs.
    pub fn num_threads(&self) -> usize {
        if self.requested == 0 {
            std::thread::available_parallelism().map_or(1, |n| n.get())
        } else {
            self.requested
        }
    }

    /// Changes the number of workers (`0` = one per core); takes effect on the next call.
    pub fn set_num_threads(&mut self, num_threads: usize) {
        if num_threads != self.requested {
            self.requested = num_threads;
            self.pool = None;
        }
    }

    /// Runs `f` inside the pool, building it first if needed.
    pub fn install<R: Send>(&mut self, f: impl FnOnce() -> R + Send) -> R {
        let pid = std::process::id();
        if pid != self.pid {
            // After fork the old pool's threads are gone; dropping it would wait on them.
            if let Some(p) = self.pool.take() {
                std::mem::forget(p);
            }
            self.pid = pid;
        }
        let n = self.num_threads();
        let pool = self.pool.get_or_insert_with(|| {
            ThreadPoolBuilder::new()
                .num_threads(n)
                .thread_name(|i| format!("quad-sim-{i}"))
                .build()
                .expect("failed to start the simulator's thread pool")
        });
        pool.install(f)
    }
}

impl std::fmt::Debug for Pool {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Pool({} threads)", self.num_threads())
    }
}
