#!/usr/bin/env bash
# The paper's question (issue 15): the fused pair passes the compiler generates against the
# paper's literal matrix formulation (`implementation = "matrix"`: CSR interaction matrices,
# nalgebra-sparse, gathers and products on the scene's execution), on the default dam break
# at 10^4, 10^5 and 10^6 fluid particles, serial and on 2 threads, with peak memory per
# particle. Prints a Markdown table (medians of `sph bench`, the two run one after the other
# at each size and thread count).
#
# Run from the repository root after `cargo build --release`:
#   sph-bench/matrix_vs_fused.sh [THREADS...]        (default: 1 2)
set -euo pipefail
sph=target/release/sph
threads=("${@:-1 2}")
read -r -a threads <<<"${threads[*]}"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
for impl in generated matrix; do
  sed "s/^\[scheme\]/[scheme]\nimplementation = \"$impl\"/" scenes/dam_break.toml >"$dir/$impl.toml"
done
# `resolution steps warmup`: a/dx = 100, 316, 1000 give 10 000, 99 856 and 10^6 fluid particles.
sizes=("100 50 5" "316 10 2" "1000 4 1")
measure() { # impl threads resolution steps warmup -> "ms B/particle"
  "$sph" bench "$dir/$1.toml" --threads "$2" --resolution "$3" --steps "$4" --warmup "$5" 2>&1 |
    awk '/time per step/ { ms = $5 } /^memory:/ { for (i = 1; i <= NF; i++) if ($i == "B") b = $(i-1) }
         END { print ms, b }'
}
echo "| fluid particles | threads | fused ms/step | matrix ms/step | matrix / fused | fused B/particle | matrix B/particle |"
echo "| --- | --- | --- | --- | --- | --- | --- |"
for size in "${sizes[@]}"; do
  read -r res steps warmup <<<"$size"
  for t in "${threads[@]}"; do
    read -r f_ms f_b <<<"$(measure generated "$t" "$res" "$steps" "$warmup")"
    read -r m_ms m_b <<<"$(measure matrix "$t" "$res" "$steps" "$warmup")"
    ratio=$(awk -v a="$m_ms" -v b="$f_ms" 'BEGIN { printf "%.1f", a / b }')
    n=$(awk -v r="$res" 'BEGIN { printf "%d", r * r }')
    echo "| $n | $t | $f_ms | $m_ms | $ratio | $f_b | $m_b |"
  done
done
