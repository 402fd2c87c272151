#!/usr/bin/env bash
# The tests: set up (Debian packages), configure and build everything (Release, warnings as errors), run ctest.
# Exits non-zero on any failure.
#   scripts/test.sh              the CI suite (ctest label "full" excluded)
#   scripts/test.sh --full       everything, including the long runs labelled "full"
#   scripts/test.sh --sanitize   the same suite built with ASan + UBSan (CMake preset "asan", folder build-asan);
#                                known reports from inside Mesa/the validation layer are suppressed by
#                                tests/sanitize/*.supp (one reason per entry); any other report fails its test
#   scripts/test.sh -- ARGS      extra arguments passed to ctest (e.g. -R Golden, or -L "cpu|scene" with --sanitize)
# Without --sanitize and without ctest ARGS (the CI run), a second stage builds the loader, runtime, ECS and
# fuzz-corpus tests (no GPU, no Embree) with ASan + UBSan in build-asan and runs them there.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

full=0
sanitize=0
ctest_args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --full) full=1 ;;
    --sanitize) sanitize=1 ;;
    --) shift; ctest_args+=("$@"); break ;;
    -h|--help) sed -n '2,9p' "$0"; exit 0 ;;
    *) echo "test.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done

scripts/setup.sh
jobs="$(nproc 2>/dev/null || echo 2)"
preset=release
build=build
sanitizer_env() {
  local supp="$root/tests/sanitize"
  # halt_on_error: the first report ends the test (and fails it); detect_leaks: LeakSanitizer at exit.
  export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:abort_on_error=0:suppressions=$supp/asan.supp${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
  export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$supp/ubsan.supp${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
}
if [ $sanitize -eq 1 ]; then
  preset=asan
  build=build-asan
  sanitizer_env
fi
cmake --preset "$preset" >/dev/null
cmake --build "$build" -j"$jobs"

labels=()
if [ $full -eq 0 ]; then labels=(-LE full); fi
ctest --test-dir "$build" --output-on-failure -j"$jobs" "${labels[@]}" "${ctest_args[@]}"

if [ $sanitize -eq 0 ] && [ ${#ctest_args[@]} -eq 0 ]; then
  echo "== the loader, runtime, ECS and fuzz-corpus tests under ASan + UBSan (build-asan)"
  sanitizer_env
  cmake --preset asan >/dev/null
  cmake --build build-asan -j"$jobs" --target ecs_tests runtime_tests scene_tests \
    fuzz_scene_json_replay fuzz_gltf_replay fuzz_settings_cli_replay
  ctest --test-dir build-asan --output-on-failure -j"$jobs" -L '^(scene|runtime|ecs|fuzz)$'
fi
