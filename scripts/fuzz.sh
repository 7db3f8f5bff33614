#!/usr/bin/env bash
# Builds and runs yawlab's fuzz targets (fuzz/, cargo-fuzz on the nightly toolchain) one after another,
# SECONDS each (default 600), and prints per target the executions, the coverage libFuzzer reports
# (`cov:` edges and `ft:` features) and whether it crashed.
#
#   scripts/fuzz.sh [SECONDS] [TARGET...]      # default: every target of `cargo fuzz list`
#
# Needs `cargo install cargo-fuzz` and `rustup toolchain install nightly`. New inputs go to
# fuzz/target/corpus/<target>/ (git-ignored); the committed seeds in fuzz/corpus/<target>/ are read, never
# written. A crash leaves its input in fuzz/artifacts/<target>/: copy it to tests/fuzz-regressions/<target>/
# so `cargo test --test suite fuzz_regressions::` keeps checking it, then fix the library. One process per target
# (this is a shared 2-core machine). FUZZ_SANITIZER picks the sanitizer (default none: the code under test
# is safe Rust, and without AddressSanitizer a target runs several times faster; `address` to check the
# dependencies' unsafe code too).
set -euo pipefail

cd "$(dirname "$0")/.."
seconds="${1:-600}"
shift || true
sanitizer="${FUZZ_SANITIZER:-none}"
fuzz=(cargo +nightly fuzz)

if ! cargo fuzz --version >/dev/null 2>&1; then
    echo "fuzz.sh: cargo-fuzz is not installed: cargo install cargo-fuzz" >&2
    exit 2
fi
if [ "$#" -gt 0 ]; then
    targets=("$@")
else
    mapfile -t targets < <("${fuzz[@]}" list)
fi

# Release build with debug assertions and overflow checks (cargo-fuzz's default), so an overflow panics.
"${fuzz[@]}" build --sanitizer "$sanitizer"

logs=fuzz/target/logs
mkdir -p "$logs"
summary=()
status=0
for target in "${targets[@]}"; do
    work="fuzz/target/corpus/$target"
    mkdir -p "$work" "fuzz/artifacts/$target"
    before=$(find "fuzz/artifacts/$target" -type f | wc -l)
    log="$logs/$target.log"
    echo "fuzz.sh: $target for ${seconds} s (log: $log)"
    set +e
    "${fuzz[@]}" run --sanitizer "$sanitizer" "$target" "$work" "fuzz/corpus/$target" -- \
        -max_total_time="$seconds" -timeout=30 -print_final_stats=1 \
        >"$log" 2>&1
    rc=$?
    set -e
    # The last status line (`#N ... cov: C ft: F ...`) and the final stats.
    execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | awk '{s += $2} END {print s + 0}')
    line=$(grep -E '^#[0-9]+.*cov: ' "$log" | tail -n 1 || true)
    cov=$(sed -nE 's/.*cov: ([0-9]+).*/\1/p' <<<"$line")
    ft=$(sed -nE 's/.*ft: ([0-9]+).*/\1/p' <<<"$line")
    crashes=$(($(find "fuzz/artifacts/$target" -type f | wc -l) - before))
    if [ "$rc" -ne 0 ]; then
        status=1
        echo "fuzz.sh: $target stopped (exit $rc); see $log and fuzz/artifacts/$target/" >&2
    fi
    summary+=("$(printf '%-16s %12s %8s %8s %8s' "$target" "${execs:-?}" "${cov:-?}" "${ft:-?}" "$crashes")")
done

printf '\n%-16s %12s %8s %8s %8s\n' target executions cov ft crashes
printf '%s\n' "${summary[@]}"
exit "$status"
