//! A steady step allocates nothing (issue 31, target 5), nor does a restore
//! after the first (rollback restores every frame): a counting global
//! allocator around two fighters in guard, and then trading blows. This
//! file holds one test so that nothing else runs in its process.

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

use knockabout::arena::{Arena, Spawn};
use knockabout::character::Action;
use knockabout::physics::Terrain;

struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static COUNTING: Counting = Counting;

#[test]
fn a_steady_two_fighter_step_and_a_repeated_restore_allocate_nothing() {
    let mut arena = Arena::new(Terrain::flat(20.0), &[Spawn::new(-0.45, 1.0), Spawn::new(0.45, -1.0)]);
    // Warm up: the buffers grow to the most contacts they meet.
    for t in 0..600 {
        if t % 100 == 50 {
            arena.act(0, Action::Jab);
            arena.act(1, Action::Protect);
        }
        arena.step();
    }
    let before = ALLOCATIONS.load(Ordering::Relaxed);
    for _ in 0..500 {
        arena.step();
    }
    let standing = ALLOCATIONS.load(Ordering::Relaxed) - before;
    assert_eq!(standing, 0, "{standing} allocations in 500 steady steps ({} a step)", standing as f32 / 500.0);

    // Restores of two states in turn, into the spare buffers the first ones
    // made and grew; the state comes back all the same.
    let early = arena.snapshot();
    for _ in 0..50 {
        arena.step();
    }
    let late = arena.snapshot();
    for bytes in [&early, &late, &early, &late] {
        arena.restore(bytes).expect("its own snapshot");
    }
    let before = ALLOCATIONS.load(Ordering::Relaxed);
    for k in 0..20 {
        arena.restore(if k % 2 == 0 { &early } else { &late }).expect("its own snapshot");
    }
    let restoring = ALLOCATIONS.load(Ordering::Relaxed) - before;
    assert_eq!(restoring, 0, "{restoring} allocations in 20 restores");
    assert_eq!(arena.snapshot(), late);
}
