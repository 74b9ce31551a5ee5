#!/usr/bin/env bash
# Builds the scenario loader's libFuzzer target with clang, ASan and UBSan in
# BUILD_DIR (its own build folder) and fuzzes it for SECONDS, starting from the
# scenarios in data/. Fails (exit code != 0) on any crash, uncaught exception,
# sanitizer report, leak, hang (> 10 s on one input) or memory use over 2 GB;
# the input that did it is left in BUILD_DIR/fuzz_artifacts/ (docs/robustness.md).
# Usage: tests/fuzz/run_fuzz.sh [BUILD_DIR [SECONDS]]   (defaults: build-fuzz, 60)
set -euo pipefail
src="$(cd "$(dirname "$0")/../.." && pwd)"
build="${1:-build-fuzz}"; seconds="${2:-60}"
cmake -S "$src" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
      -DNWT_FUZZ=ON -DNWT_BUILD_TESTS=OFF > /dev/null
cmake --build "$build" --target fuzz_scenario --parallel "${NWT_JOBS:-2}"
mkdir -p "$build/fuzz_corpus" "$build/fuzz_artifacts"
# The first folder receives the new inputs; data/ and tests/fuzz/corpus/ (inputs
# with `#set` overrides) seed it and are only read.
"$build/tests/fuzz/fuzz_scenario" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -dict="$src/tests/fuzz/scenario.dict" -artifact_prefix="$build/fuzz_artifacts/" \
    -print_final_stats=1 "$build/fuzz_corpus" "$src/data" "$src/tests/fuzz/corpus"
