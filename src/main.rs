//! `undex-daa`: thin entry point; the library does the work.

mod cli;

use clap::Parser as _;

fn main() {
    undex_daa::files::interrupt::install();
    let parsed = match cli::Cli::try_parse() {
        Ok(parsed) => parsed,
        Err(e) => std::process::exit(cli::usage(e)),
    };
    let code = match cli::execute(parsed) {
        // A signal after the command's last poll: its outputs are whole, but it is not a run
        // that ended by itself (exit 130, saying what was written).
        Ok(_) if undex_daa::files::interrupt::requested() => {
            undex_daa::files::interrupt::end_interrupted(
                undex_daa::files::interrupt::Ending::AfterLastPoll,
            )
        }
        Ok(code) => code,
        Err(e) if cli::is_closed_pipe(&e) => 0,
        Err(e) => {
            cli::say!("error: {}", cli::cut_long_lines(&format!("{e:#}")));
            if undex_daa::files::interrupt::requested() {
                130
            } else {
                2
            }
        }
    };
    std::process::exit(code);
}
