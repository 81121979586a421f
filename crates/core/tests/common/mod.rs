//! Helpers shared by the optimizer test files (`mod common;` in each).

/// Runs `f` on a rayon pool of `threads` threads.
pub fn in_pool<T: Send>(threads: usize, f: impl FnOnce() -> T + Send) -> T {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("pool")
        .install(f)
}

/// Calls `$body` once per listed algorithm type, with its default configuration bound to
/// `$alg`: `for_each_default!(alg in [Nsga2, Mopso] => check(&alg))`.
#[macro_export]
macro_rules! for_each_default {
    ($alg:ident in [$($ty:ty),+ $(,)?] => $body:expr) => {{
        $(
            {
                let $alg = <$ty>::default();
                $body;
            }
        )+
    }};
}
