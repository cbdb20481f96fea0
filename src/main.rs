//! `sgltc`: the command-line front end (see `sgltc --help`).

mod cli;

fn main() -> std::process::ExitCode {
    cli::main()
}
