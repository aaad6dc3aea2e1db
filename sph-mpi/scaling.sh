#!/usr/bin/env bash
# Strong and weak scaling of the MPI runs on this machine (the README's table): each line is
# one `mpi_scaling` run, rank 0's `key=value` summary. Usage: sph-mpi/scaling.sh [MAX_RANKS]
# [REPEATS] (defaults: the number of cores, 3): every configuration runs REPEATS times,
# interleaved with the others (quote the median: the machine is shared). One rayon thread per
# rank, except the shared-memory baseline (one rank, as many threads as the largest run has
# ranks).
set -euo pipefail
cd "$(dirname "$0")/.."
max=${1:-$(nproc)}
repeats=${2:-3}
cargo build --release -p sph-mpi --features mpi --example mpi_scaling
probe=target/release/examples/mpi_scaling
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
run() { # ranks threads scene resolution steps
    RAYON_NUM_THREADS=$2 mpirun -np "$1" --oversubscribe --bind-to none "$probe" "$3" "$4" "$5"
}
ranks=(1)
p=2; while [ "$p" -le "$max" ]; do ranks+=("$p"); p=$((p * 2)); done
for rep in $(seq "$repeats"); do
    echo "# strong scaling: the same scene on more ranks"
    for r in "${ranks[@]}"; do run "$r" 1 taylor_green 200 200; done
    run 1 "$max" taylor_green 200 200
    for r in "${ranks[@]}"; do run "$r" 1 dam_break_3d 16 100; done
    run 1 "$max" dam_break_3d 16 100
    echo "# weak scaling: particles per rank held (resolution ∝ ranks^(1/D))"
    for r in "${ranks[@]}"; do
        run "$r" 1 taylor_green "$(python3 -c "print(round(141 * $r ** 0.5))")" 200
    done
    for r in "${ranks[@]}"; do
        run "$r" 1 dam_break_3d "$(python3 -c "print(round(13 * $r ** (1 / 3)))")" 100
    done
done
