#!/usr/bin/env bash
# Usage: tests/results_hashes.sh OUT
# The "results unchanged" check of a refactor: packages the FMUs, runs every
# standard scenario and `kitesim table2`, and writes OUT/hashes.txt, the
# sha256 of every results.csv and table2*.csv. Run it before and after a
# change that must not move a bit, then `diff BEFORE/hashes.txt AFTER/hashes.txt`.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=$(mkdir -p "$1" && cd "$1" && pwd)
cd "$root"
cargo xtask fmu >/dev/null
cargo build --release --quiet -p kitesim
export KITE_FMU_DIR="${CARGO_TARGET_DIR:-$root/target}/fmu"
ks="${CARGO_TARGET_DIR:-$root/target}/release/kitesim"
rm -rf "$out/runs" "$out/table2" "$out/failures.txt"
mkdir -p "$out/runs"
for f in scenarios/*.toml; do
  n=$(basename "$f" .toml)
  "$ks" run "$n" --out "$out/runs/$n" --no-plots >"$out/runs/$n.log" 2>&1 ||
    echo "run $n failed (exit $?)" >>"$out/failures.txt"
done
"$ks" table2 --out "$out/table2" >"$out/table2.log" 2>&1 || echo "table2 failed" >>"$out/failures.txt"
(cd "$out" && find runs table2 -name 'results.csv' -o -name 'table2*.csv' | sort | xargs sha256sum) >"$out/hashes.txt"
echo "$(wc -l <"$out/hashes.txt") files hashed in $out/hashes.txt"
[ ! -s "$out/failures.txt" ] || { cat "$out/failures.txt"; exit 1; }
