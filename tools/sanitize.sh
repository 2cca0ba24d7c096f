#!/usr/bin/env bash
# Builds with AddressSanitizer + UndefinedBehaviorSanitizer (clang) and runs the whole test
# suite under it, corpus replays included; `tools/sanitize.sh tsan` builds with ThreadSanitizer
# and runs the tests that use threads. Fails when a sanitizer or a test does.
set -euo pipefail
cd "$(dirname "$0")/.."
mode=${1:-asan-ubsan}
cmake --preset "$mode" >/dev/null
cmake --build --preset "$mode" -j"$(nproc)"
# Leaks inside GTK, fontconfig and GLib's type system are the libraries' own (one-time caches).
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:detect_stack_use_after_return=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$PWD/tools/tsan.supp"
dir=build-asan
# Hosts built outside this sanitized tree (Python, Inkscape, a downstream project) cannot load a
# sanitized module; the plugin code they drive runs under every other test here.
filter=(-E '^(python|inkscape|sdk)\.')
if [ "$mode" = tsan ]; then
    dir=build-tsan
    filter=(-R 'Thread|Tiling|Progressive|RenderAbi|Extremes|FastPaths|replay')
fi
ctest --test-dir "$dir" --output-on-failure -j2 "${filter[@]}"
