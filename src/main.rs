//! The `curvebridge` command: a thin layer that parses arguments and calls one library
//! function per subcommand (see `curvebridge::cli`).

use clap::Parser;

fn main() {
    let cli = curvebridge::cli::Cli::parse();
    if let Err(err) = curvebridge::cli::run(cli) {
        eprintln!("error: {}", curvebridge::cli::one_line(&err));
        std::process::exit(1);
    }
}
