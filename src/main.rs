//! The `surfdem` command line; all logic lives in the library (`surfdem::cli`).
fn main() -> std::process::ExitCode {
    surfdem::cli::main()
}
