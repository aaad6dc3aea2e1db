#!/usr/bin/env bash
# Cost per particle-step against size (issue 15): the default dam break at 10^4, 10^5 and
# 10^6 fluid particles (a/dx = 100, 316, 1000), serial and on 2 threads. Prints a Markdown
# table of `sph bench`'s figures: median time per step (quartiles), nanoseconds per
# particle-step (fluid and wall particles) and its ratio to the smallest size's, pair
# evaluations per second in the rate passes, the neighbour search's share of a step, peak
# memory per particle, and the speed-up of the threads over one.
#
# The shared machine switches between a fast and a slow state (the same binary runs up to
# twice as long per step in the slow one), so the sizes are measured in turn, ROUNDS times
# (default 3), and each row keeps its round with the lowest median: the sizes' ratios are
# then of runs in the same state, not of whichever state each run met.
#
# Run from the repository root after `cargo build --release`:
#   [ROUNDS=N] sph-bench/n_sweep.sh [THREADS...]        (default: 1 2)
set -euo pipefail
sph=target/release/sph
rounds=${ROUNDS:-3}
threads=("${@:-1 2}")
read -r -a threads <<<"${threads[*]}"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cp scenes/dam_break.toml "$dir/dam_break.toml"
# `resolution steps warmup`
sizes=("100 300 10" "316 30 3" "1000 6 1")
measure() { # threads resolution steps warmup -> "ms q1 q3 particle-steps/s pairs/s neighbours% B/particle"
  "$sph" bench "$dir/dam_break.toml" --threads "$1" --resolution "$2" --steps "$3" --warmup "$4" 2>&1 |
    awk '/^time per step/ { ms = $5; q1 = $8; q3 = $10 }
         /^particle-steps per second/ { ps = $NF }
         /^pair evaluations per second/ { for (i = 1; i <= NF; i++) if ($i ~ /^[0-9.]+e[0-9]+$/) pe = $i }
         /^split:/ { nb = $3 }
         /^memory:/ && !b { for (i = 1; i <= NF; i++) if ($i == "B" && !b) b = $(i-1) }
         END { print ms, q1, q3, ps, pe, nb, b }'
}
declare -A best
for ((round = 1; round <= rounds; round++)); do
  for size in "${sizes[@]}"; do
    read -r res steps warmup <<<"$size"
    for t in "${threads[@]}"; do
      row=$(measure "$t" "$res" "$steps" "$warmup")
      key="$res $t"
      old=${best[$key]:-}
      if [ -z "$old" ] || awk -v a="${row%% *}" -v b="${old%% *}" 'BEGIN { exit !(a < b) }'; then
        best[$key]=$row
      fi
    done
  done
done
echo "| fluid particles | threads | ms per step (quartiles) | ns per particle-step | vs 10⁴ | pair evaluations/s | neighbours | B/particle | speed-up |"
echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"
declare -A smallest
for size in "${sizes[@]}"; do
  read -r res _ _ <<<"$size"
  serial=""
  for t in "${threads[@]}"; do
    read -r ms q1 q3 ps pe nb b <<<"${best[$res $t]}"
    [ -z "$serial" ] && serial=$ms
    ns=$(awk -v p="$ps" 'BEGIN { printf "%.0f", 1e9 / p }')
    [ -z "${smallest[$t]:-}" ] && smallest[$t]=$ns
    vs=$(awk -v a="$ns" -v b="${smallest[$t]}" 'BEGIN { printf "%.2f", a / b }')
    up=$(awk -v a="$serial" -v b="$ms" 'BEGIN { printf "%.2f", a / b }')
    n=$(awk -v r="$res" 'BEGIN { printf "%d", r * r }')
    echo "| $n | $t | $ms ($q1–$q3) | $ns | $vs | $pe | $nb | $b | $up |"
  done
done
echo
echo "Best of $rounds rounds per row (lowest median)."
