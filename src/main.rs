//! The `yawlab` binary: parses the command line and dispatches. With no subcommand it opens the
//! visualiser; the subcommands compute what the thesis computes, headless.

mod cli;

fn main() -> std::process::ExitCode {
    cli::main()
}
