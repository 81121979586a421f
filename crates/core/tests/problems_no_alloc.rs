//! `Problem::evaluate` of every test problem allocates nothing (ARCHITECTURE.md, "Performance").

use imoabc_core::problems::{by_name, Rosenbrock, Uf, Zdt, NAMES};
use imoabc_core::Problem;
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

/// Counts the allocations made by the current thread.
struct Counting;

thread_local! {
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.with(|c| c.set(c.get() + 1));
        // SAFETY: forwarded unchanged to the system allocator.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: `ptr` was allocated by `System` with `layout`.
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations_during(f: impl FnOnce()) -> usize {
    let before = ALLOCATIONS.with(Cell::get);
    f();
    ALLOCATIONS.with(Cell::get) - before
}

#[test]
fn evaluate_does_not_allocate() {
    for name in NAMES {
        let p = by_name(name).unwrap();
        let x: Vec<f64> = p
            .bounds()
            .iter()
            .map(|(lo, hi)| 0.3 * lo + 0.7 * hi)
            .collect();
        let mut f = vec![0.0; p.n_objectives()];
        let n = allocations_during(|| {
            for _ in 0..10 {
                std::hint::black_box(p.evaluate(std::hint::black_box(&x), &mut f));
            }
        });
        assert_eq!(n, 0, "{name} allocated {n} times in 10 evaluations");
        assert!(f.iter().all(|v| v.is_finite()), "{name}: {f:?}");
    }
    // Concrete types too (not through the box), and the bad-length path.
    let uf = Uf::new(9, 7).unwrap();
    let zdt = Zdt::new(6, 4).unwrap();
    let ros = Rosenbrock::new(3).unwrap();
    let (mut f3, mut f2, mut f1) = ([0.0; 3], [0.0; 2], [0.0; 1]);
    let n = allocations_during(|| {
        uf.evaluate(&[0.5; 7], &mut f3);
        zdt.evaluate(&[0.5; 4], &mut f2);
        ros.evaluate(&[0.5; 3], &mut f1);
        uf.evaluate(&[0.5; 2], &mut f3);
    });
    assert_eq!(n, 0);
}
