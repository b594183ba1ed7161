//! `plinth`: prints what [`plinth_cli::run`] returns for the command line and exits with its code.

use std::io::Write;
use std::process::ExitCode;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let outcome = plinth_cli::run(&args, &mut std::io::stdin().lock());
    let mut stderr = std::io::stderr().lock();
    let _ = stderr.write_all(outcome.stderr.as_bytes());
    let mut stdout = std::io::stdout().lock();
    match stdout
        .write_all(outcome.stdout.as_bytes())
        .and_then(|_| stdout.flush())
    {
        Ok(()) => ExitCode::from(outcome.code),
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => ExitCode::from(outcome.code),
        Err(e) => {
            let _ = writeln!(stderr, "error: cannot write the output: {e}");
            ExitCode::from(1)
        }
    }
}
