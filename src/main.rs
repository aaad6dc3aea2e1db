//! The `sph` program; see [`sph::cli`].

fn main() -> std::process::ExitCode {
    sph::cli::main()
}
