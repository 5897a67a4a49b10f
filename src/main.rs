//! The `mosculp` binary: parses arguments and hands over to [`mosculp::cli`].
fn main() -> std::process::ExitCode {
    mosculp::cli::main()
}
