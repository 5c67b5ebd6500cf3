//! A counting global allocator for tests that prove a code path does not touch the heap.
//!
//! Counts are kept per thread, so tests running in parallel do not see each other's allocations.
//! Install it once per test binary and wrap the code under test:
//!
//! ```ignore
//! #[path = "../common/alloc_counter.rs"]
//! mod alloc_counter;
//! #[global_allocator]
//! static ALLOCATOR: alloc_counter::CountingAllocator = alloc_counter::CountingAllocator;
//!
//! alloc_counter::assert_no_heap("rnea", || rnea(&model, &mut data, &q, &v, &a));
//! ```

#![allow(dead_code)]

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

/// Forwards to the system allocator and counts every call made by the current thread.
pub struct CountingAllocator;

/// Heap operations of one thread: allocations (incl. zeroed), reallocations and frees.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct HeapOps {
    pub allocs: u64,
    pub reallocs: u64,
    pub frees: u64,
}

impl HeapOps {
    pub fn total(&self) -> u64 {
        self.allocs + self.reallocs + self.frees
    }
}

thread_local! {
    // const-initialised Cells without destructors: reading them never allocates
    static ALLOCS: Cell<u64> = const { Cell::new(0) };
    static REALLOCS: Cell<u64> = const { Cell::new(0) };
    static FREES: Cell<u64> = const { Cell::new(0) };
}

#[inline]
fn bump(counter: &'static std::thread::LocalKey<Cell<u64>>) {
    // try_with: the thread's storage may already be gone while it shuts down
    let _ = counter.try_with(|c| c.set(c.get() + 1));
}

unsafe impl GlobalAlloc for CountingAllocator {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        bump(&ALLOCS);
        unsafe { System.alloc(layout) }
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        bump(&ALLOCS);
        unsafe { System.alloc_zeroed(layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        bump(&REALLOCS);
        unsafe { System.realloc(ptr, layout, new_size) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        bump(&FREES);
        unsafe { System.dealloc(ptr, layout) }
    }
}

/// Heap operations of the current thread so far.
pub fn heap_ops() -> HeapOps {
    HeapOps {
        allocs: ALLOCS.with(Cell::get),
        reallocs: REALLOCS.with(Cell::get),
        frees: FREES.with(Cell::get),
    }
}

/// Runs `f` and returns its result with the heap operations it made on this thread.
pub fn count_heap_ops<R>(f: impl FnOnce() -> R) -> (R, HeapOps) {
    let before = heap_ops();
    let result = std::hint::black_box(f());
    let after = heap_ops();
    let ops = HeapOps {
        allocs: after.allocs - before.allocs,
        reallocs: after.reallocs - before.reallocs,
        frees: after.frees - before.frees,
    };
    (result, ops)
}

/// Runs `f` and panics, naming `what`, if it allocated, reallocated or freed heap memory.
#[track_caller]
pub fn assert_no_heap<R>(what: &str, f: impl FnOnce() -> R) -> R {
    let (result, ops) = count_heap_ops(f);
    assert!(ops.total() == 0, "{what} touched the heap: {ops:?}");
    result
}
