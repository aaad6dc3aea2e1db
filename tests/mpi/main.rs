//! The MPI tests (`cargo test --release --features mpi --test mpi`; needs `mpirun`, e.g.
//! Debian's openmpi-bin): on `mpirun -np 2` and `-np 4 --oversubscribe`,
//!
//! - [`ranks`]: the library's runs over MPI equal one process bit for bit;
//! - [`program`]: `mpirun -np P sph run SCENE` writes what `sph run SCENE` writes (the same
//!   `diagnostics.csv`, `probes.csv` and reports byte for byte, the same particles in its
//!   frames' pieces), and its checkpoints resume on another number of ranks.
//!
//! A plain `main` (the test has `harness = false`): it starts the rank runs under `mpirun`
//! and prints a line per case; the exit code says whether every case held.

mod program;
mod ranks;

use std::process::{Command, ExitCode, Output};

fn main() -> ExitCode {
    if std::env::var_os(ranks::RANK_ENV).is_some() {
        return ranks::as_rank();
    }
    let exe = std::env::current_exe().expect("the test's own path");
    let mut failed = Vec::new();
    for np in [2, 4] {
        let out = mpirun(np, &exe, &[], &[(ranks::RANK_ENV, "1")]);
        print!("{}", String::from_utf8_lossy(&out.stdout));
        eprint!("{}", String::from_utf8_lossy(&out.stderr));
        if !out.status.success() {
            failed.push(format!("library runs on {np} ranks ({})", out.status));
        }
    }
    failed.extend(program::cases());
    if failed.is_empty() {
        println!("test result: ok. runs on 2 and 4 MPI ranks equal one process bit for bit");
        ExitCode::SUCCESS
    } else {
        println!("test result: FAILED: {}", failed.join("; "));
        ExitCode::FAILURE
    }
}

/// Runs `exe args` on `np` ranks (one thread each: 4 ranks on a 2-core machine) with `env`.
pub fn mpirun(np: usize, exe: &std::path::Path, args: &[&str], env: &[(&str, &str)]) -> Output {
    let mut command = Command::new("mpirun");
    command
        .args(["-np", &np.to_string(), "--oversubscribe"])
        .arg(exe)
        .args(args)
        .env("RAYON_NUM_THREADS", "1")
        // CI containers run as root, which Open MPI refuses unless told.
        .env("OMPI_ALLOW_RUN_AS_ROOT", "1")
        .env("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1");
    for (k, v) in env {
        command.env(k, v);
    }
    command
        .output()
        .expect("mpirun starts (Debian: openmpi-bin)")
}
