#!/usr/bin/env bash
# Runs every libFuzzer target for MINUTES minutes each (default 2) under ASan + UBSan, from the
# committed seeds with the format's dictionary; the grown corpus stays in build-fuzz/corpus/
# (merge chosen inputs into fuzz/corpus/ by hand); a crash, timeout (25 s) or memory blow-up
# (2 GB) is saved to fuzz/findings/<target>/, where ctest replays it from then on.
# Usage: fuzz/run.sh [MINUTES] [TARGET...]
set -euo pipefail
cd "$(dirname "$0")/.."
minutes=${1:-2}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(scene light_json svg_metadata gel render_params light_set)
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j"$(nproc)" --target dlls $(printf 'dlls_fuzz_%s ' "${targets[@]}")
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1
for t in "${targets[@]}"; do
    dict=()
    case $t in
        scene|svg_metadata) dict=(-dict=fuzz/svg.dict) ;;
        light_json) dict=(-dict=fuzz/json.dict) ;;
    esac
    mkdir -p "fuzz/findings/$t" "build-fuzz/corpus/$t"
    echo "== $t: $minutes min"
    build-fuzz/bin/dlls_fuzz_"$t" "build-fuzz/corpus/$t" "fuzz/corpus/$t" "${dict[@]}" \
        -max_total_time=$((minutes * 60)) -timeout=25 -rss_limit_mb=2048 -max_len=262144 \
        -artifact_prefix="fuzz/findings/$t/" -print_final_stats=1
done
