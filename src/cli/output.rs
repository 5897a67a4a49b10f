//! What the commands print on standard output. Writes go through [`outln!`], which returns an
//! I/O error instead of panicking as `println!` does, so output into a closed pipe
//! (`mosculp sculpt --json | head -1`) ends the command quietly: [`is_broken_pipe`] tells
//! `main` to exit 0, as `head` and ripgrep expect.

/// `println!` that returns `std::io::Result<()>` (use with `?`): a line on standard output.
macro_rules! outln {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        writeln!(std::io::stdout().lock(), $($arg)*)
    }};
}
pub(crate) use outln;

/// Whether `error` (or any of its causes) is a write into a pipe whose reader has gone.
pub fn is_broken_pipe(error: &anyhow::Error) -> bool {
    error.chain().any(|cause| {
        cause
            .downcast_ref::<std::io::Error>()
            .is_some_and(|e| e.kind() == std::io::ErrorKind::BrokenPipe)
    })
}
