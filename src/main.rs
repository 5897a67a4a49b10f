//! The `mosculp` binary: the command line ([`cli`]) over the `mosculp` library. Everything the
//! commands do is in the library; this crate parses flags, shows progress and reports.

mod cli;

fn main() -> std::process::ExitCode {
    cli::main()
}
