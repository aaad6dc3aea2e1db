//! The `sph` program; see [`sph::cli`].

fn main() -> std::process::ExitCode {
    // Output piped into a reader that stops early (`sph plan | head`) ends the program
    // quietly, as Unix tools do, instead of a panic on the failed write: Rust starts programs
    // with SIGPIPE ignored, and this restores the default action.
    #[cfg(unix)]
    // SAFETY: setting a signal's disposition to the default before any thread starts.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
    sph::cli::main()
}
