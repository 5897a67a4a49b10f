#!/usr/bin/env bash
# Fuzzes mosculp's readers with libFuzzer on stable Rust (libfuzzer-sys with the
# SanitizerCoverage passes cargo-fuzz uses, without AddressSanitizer, which needs nightly).
#
# Usage: bash fuzz/run.sh [TARGET|all] [RUNS] [SECONDS]
#   TARGET   bvh, stl, obj, threemf, threemf_model, glb, gltf or profile; `all` (default) runs each in turn
#   RUNS     executions per target (default 10000000; 0: no cap); SECONDS caps each
#            target's time (default 0: no cap). Findings land in fuzz/artifacts/TARGET/, each
#            target's log in fuzz/artifacts/TARGET/last-run.log; the exit status is 1 when a
#            target found something (the other targets still run).
# Environment: FUZZ_BUILD_ONLY=1 builds and exits; FUZZ_JOBS=N cargo build jobs (default 1).
#
# One process at a time under `nice -n 19` (the machine is shared). Per input: no panic,
# no run over 1 s (-timeout=1), no memory over 1 GiB held (the harness's counting
# allocator aborts; -rss_limit_mb=2048 as a second net), inputs up to 1 MiB (-max_len).
# The corpus starts from real files (seed.sh) and grows in fuzz/corpus/TARGET/.
set -euo pipefail
cd "$(dirname "$0")"

target=${1:-all}
runs=${2:-10000000}
seconds=${3:-0}
triple=$(rustc -vV | sed -n 's/^host: //p')

export RUSTFLAGS="-Cpasses=sancov-module -Cllvm-args=-sanitizer-coverage-level=4 \
-Cllvm-args=-sanitizer-coverage-inline-8bit-counters -Cllvm-args=-sanitizer-coverage-pc-table \
-Cllvm-args=-sanitizer-coverage-trace-compares -Cllvm-args=-sanitizer-coverage-stack-depth \
--cfg fuzzing -Cdebug-assertions -Coverflow-checks"
# --target keeps build scripts and proc macros out of the instrumentation.
nice -n 19 cargo build --release --locked --target "$triple" --bins -j "${FUZZ_JOBS:-1}"
[[ ${FUZZ_BUILD_ONLY:-0} == 1 ]] && exit 0

bash seed.sh
if [[ $target == all ]]; then
    targets=(bvh stl obj threemf threemf_model glb gltf profile)
else
    targets=("$target")
fi
[[ $runs == 0 ]] && runs=-1
status=0
for t in "${targets[@]}"; do
    mkdir -p "artifacts/$t"
    echo "== fuzzing $t: $runs runs, at most $seconds s (0: no cap)" >&2
    log="artifacts/$t/last-run.log"
    set +e
    nice -n 19 "target/$triple/release/$t" "corpus/$t" \
        -runs="$runs" -max_total_time="$seconds" -timeout=1 -rss_limit_mb=2048 \
        -max_len=1048576 -print_final_stats=1 -artifact_prefix="artifacts/$t/" > "$log" 2>&1
    code=$?
    set -e
    grep -E '^(stat::(number_of_executed_units|average_exec_per_sec|new_units_added|peak_rss_mb)|==[0-9]+== ERROR|==mosculp-fuzz==|SUMMARY|artifact_prefix|Test unit written)' "$log" >&2 || true
    grep -E '^#[0-9]+\s+(DONE|INITED)' "$log" | tail -2 >&2 || true
    if [[ $code -ne 0 ]]; then
        echo "== $t: finding kept in fuzz/artifacts/$t/ (log: $log)" >&2
        status=1
    fi
done
exit $status
