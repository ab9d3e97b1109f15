//! The command-line handling shared by the measurement examples (`worst_case`,
//! `instructions`; included with `#[path]`): `--help` prints the usage and exits 0, a bad
//! option prints the error and the usage and exits 2, never a panic.

use std::process::ExitCode;

/// The options `parse` reads, or the exit code to return at once: success after printing
/// `usage` where `parse` found `--help` (`Ok(None)`), 2 after printing its error and
/// `usage` to standard error.
pub fn options_or_exit<T>(
    name: &str,
    usage: &str,
    parse: impl FnOnce() -> Result<Option<T>, String>,
) -> Result<T, ExitCode> {
    match parse() {
        Ok(Some(opts)) => Ok(opts),
        Ok(None) => {
            println!("{usage}");
            Err(ExitCode::SUCCESS)
        }
        Err(e) => {
            eprintln!("{name}: {e}\n{usage}");
            Err(ExitCode::from(2))
        }
    }
}
