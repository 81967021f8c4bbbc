//! The soak in `make test`: ten simulated minutes of CPU against CPU at
//! random levels and stages, shoved at random (`knockabout soak` runs an
//! hour). Nothing may go non-finite, come apart, fly off, sink into the
//! floor, pass through the other fighter or leave the stage, and the live
//! heap stays flat. One test in this file: it owns the process's allocator.

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicIsize, Ordering};

use knockabout::measure::soak::soak;

struct Live;

static LIVE_BYTES: AtomicIsize = AtomicIsize::new(0);

unsafe impl GlobalAlloc for Live {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        LIVE_BYTES.fetch_add(layout.size() as isize, Ordering::Relaxed);
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        LIVE_BYTES.fetch_sub(layout.size() as isize, Ordering::Relaxed);
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        LIVE_BYTES.fetch_add(new_size as isize - layout.size() as isize, Ordering::Relaxed);
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static LIVE: Live = Live;

#[test]
fn ten_minutes_of_shoved_cpu_matches_break_nothing_and_leak_nothing() {
    let mut live = Vec::with_capacity(16);
    let r = soak(7, 10.0, |_, _| live.push(LIVE_BYTES.load(Ordering::Relaxed)));
    assert!(r.matches >= 4 && r.pushes >= 150, "{r:?}");
    assert_eq!(r.not_finite, 0, "{r:?}");
    assert!(r.joint_gap < 0.01, "a joint came {:.4} m apart", r.joint_gap);
    assert!(r.speed < 25.0 && r.spin < 150.0, "a body flew off: {r:?}");
    assert!(r.under_floor <= 0.0, "a body's centre went {:.3} m into the floor", r.under_floor);
    assert!(r.overlap < 0.05, "the fighters overlapped {:.3} m", r.overlap);
    // Ring-out ends a round at 6 m; a body may slide on a little after.
    assert!(r.reach < 12.0, "a body went {:.1} m from the middle", r.reach);
    // From the second minute on the live heap grows by no more than a match's worth.
    let growth = live[1..].iter().max().unwrap() - live[1];
    assert!(growth < 128 * 1024, "the live heap grew {growth} bytes: {live:?}");
}
