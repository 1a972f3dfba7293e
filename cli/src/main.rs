//! The `pfc` command: see `pfc --help` and the crate documentation of `pfc_cli`.
#![deny(missing_docs)]

fn main() {
    std::process::exit(pfc_cli::commands::main());
}
