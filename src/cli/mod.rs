//! The `mosculp` command line (the binary's glue, not part of the library): clap definitions ([`args`]), and one file per command that
//! resolves its flags into library options, runs the library, and reports to people or as
//! JSON. No geometry lives here.

mod args;
mod batch;
mod batch_args;
mod cues_cmd;
mod inspect_cmd;
mod motion_input;
mod output;
mod preview;
mod print_cmd;
mod progress;
#[cfg(feature = "render")]
mod render_cmd;
mod retarget_cmd;
mod sculpt_cmd;
#[cfg(feature = "video")]
mod track_cmd;
mod volumes_cmd;

use std::process::ExitCode;

use clap::Parser;

use args::{Cli, Command};

/// Runs the binary: parses the command line, runs the command, prints errors with their
/// causes, and returns the documented exit code ([`args::EXIT_CODES`]).
pub fn main() -> ExitCode {
    quiet_device_select();
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            let code = if e.use_stderr() { 2 } else { 0 };
            let _ = e.print();
            return ExitCode::from(code);
        }
    };
    match run(&cli) {
        Ok(code) => code,
        // The reader of our output has gone (`| head -1`): not a failure.
        Err(e) if output::is_broken_pipe(&e) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            for cause in e.chain().skip(1) {
                eprintln!("  caused by: {cause}");
            }
            ExitCode::from(1)
        }
    }
}

fn run(cli: &Cli) -> anyhow::Result<ExitCode> {
    match &cli.command {
        Command::Sculpt(args) => sculpt_cmd::run(args)?,
        Command::Print(args) => print_cmd::run_print(args)?,
        Command::Check(args) => {
            if !print_cmd::run_check(args)? {
                return Ok(ExitCode::from(3));
            }
        }
        Command::Profiles(args) => print_cmd::run_profiles(args)?,
        Command::Volumes(args) => volumes_cmd::run(args)?,
        Command::Inspect(args) => inspect_cmd::run(args)?,
        Command::Batch(args) => {
            if !batch::run(args)? {
                return Ok(ExitCode::from(batch::EXIT_SOME_FAILED));
            }
        }
        Command::Retarget(args) => retarget_cmd::run(args)?,
        #[cfg(feature = "video")]
        Command::Track(args) => track_cmd::run(args)?,
        Command::Cues(args) => cues_cmd::run(args)?,
        #[cfg(feature = "render")]
        Command::Render(args) => render_cmd::run(args)?,
        #[cfg(not(feature = "render"))]
        Command::Render(_) => anyhow::bail!(
            "this mosculp was built without rendering (cargo feature `render`); rebuild it \
             with the default features (`cargo build --release`) to render pictures"
        ),
    }
    Ok(ExitCode::SUCCESS)
}

/// Mesa's Vulkan device-selection layer probes for a Wayland display and prints an error
/// where there is none (every headless machine). It only reorders devices, which wgpu does
/// itself, so the binary turns it off (`NODEVICE_SELECT=1`) unless the user has set it.
/// Runs first in `main`, before any thread is started.
fn quiet_device_select() {
    #[cfg(feature = "render")]
    if std::env::var_os("NODEVICE_SELECT").is_none() {
        std::env::set_var("NODEVICE_SELECT", "1");
    }
}
