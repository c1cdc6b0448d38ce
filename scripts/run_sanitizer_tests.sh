#!/usr/bin/env bash
# Builds ARDL with AddressSanitizer + UndefinedBehaviorSanitizer into ./build-sanitize and runs
# the test suite there. Any report fails the run (halt_on_error, no recovery from UB). Left out:
# the tests that count allocations by interposing malloc (the sanitizer owns malloc there).
set -euo pipefail
cd "$(dirname "$0")/.."
flags="-O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=all"
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" "$@"
cmake --build build-sanitize -j "$(nproc)"
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
ctest --test-dir build-sanitize --output-on-failure -j "$(nproc)" -E "NoAllocation"
