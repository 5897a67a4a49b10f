//! A global allocator that counts the bytes held and aborts, naming the request, instead of
//! letting them pass [`MEMORY_LIMIT_BYTES`]: the fuzz targets' limit on memory per input (a
//! stable build has no sanitizer allocator hooks for libFuzzer's `-malloc_limit_mb`).
//!
//! Shared like `targets.rs`: `tests/fuzz_regressions.rs` installs it too (through `#[path]`),
//! so a committed allocation finding fails there with the same message.

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

/// The most memory the process may hold at once, in bytes: 1 GiB.
pub const MEMORY_LIMIT_BYTES: usize = 1 << 30;

/// The system allocator, counting the bytes held and refusing, with an abort that names the
/// size, any request that would take them past [`MEMORY_LIMIT_BYTES`].
pub struct CountingAllocator;

static HELD: AtomicUsize = AtomicUsize::new(0);

impl CountingAllocator {
    fn reserve(size: usize) {
        let before = HELD.fetch_add(size, Ordering::Relaxed);
        if before.saturating_add(size) > MEMORY_LIMIT_BYTES {
            over_limit(size, before);
        }
    }
}

/// Reports an allocation past the limit and aborts (no allocation here: the message is built
/// on the stack and written with `write(2)`).
#[cold]
fn over_limit(size: usize, held: usize) -> ! {
    use std::io::Write;
    let mut buf = [0u8; 160];
    let mut cursor = std::io::Cursor::new(&mut buf[..]);
    let _ = writeln!(
        cursor,
        "==mosculp-fuzz== allocation of {size} bytes with {held} held: over the 1 GiB limit"
    );
    let len = cursor.position() as usize;
    let _ = std::io::stderr().write_all(&buf[..len]);
    std::process::abort();
}

// SAFETY: every call is forwarded to `System` unchanged; only a counter is kept beside it.
unsafe impl GlobalAlloc for CountingAllocator {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        Self::reserve(layout.size());
        // SAFETY: the caller's contract is `System`'s.
        unsafe { System.alloc(layout) }
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        Self::reserve(layout.size());
        // SAFETY: as above.
        unsafe { System.alloc_zeroed(layout) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        HELD.fetch_sub(layout.size(), Ordering::Relaxed);
        // SAFETY: as above.
        unsafe { System.dealloc(ptr, layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        if new_size > layout.size() {
            Self::reserve(new_size - layout.size());
        } else {
            HELD.fetch_sub(layout.size() - new_size, Ordering::Relaxed);
        }
        // SAFETY: as above.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}
