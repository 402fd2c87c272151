#!/usr/bin/env bash
# The stiff and extreme-case report (issue Q1): runs the stiff suite (`ctest -L stiff`, build/ from
# scripts/test.sh or scripts/run.sh) and writes every case's error beside its yardstick and bound as a Markdown
# table (default docs/stiff-cases.md). Exits non-zero when a stiff test fails; the table is then not written.
#   scripts/stiff_report.sh [OUT.md]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${1:-$root/docs/stiff-cases.md}"
build="$root/build"
if [ ! -f "$build/CTestTestfile.cmake" ]; then
  echo "stiff_report.sh: $build is not configured; run scripts/test.sh (or scripts/run.sh) first" >&2
  exit 2
fi
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-$build/xdg-runtime}"
mkdir -p "$XDG_RUNTIME_DIR"
log="$(mktemp)"
trap 'rm -f "$log"' EXIT
if ! ctest --test-dir "$build" -L stiff -V >"$log" 2>&1; then
  grep -E 'Failed|FAILED' "$log" >&2 || true
  echo "stiff_report.sh: the stiff suite failed (log above); $out not written" >&2
  exit 1
fi
tmp="$out.tmp"
{
  echo "# Stiff and extreme cases"
  echo
  echo "Written by \`scripts/stiff_report.sh\` from \`ctest -L stiff\` on $(date -u +%Y-%m-%d) ($(uname -m), $(nproc) cores)."
  echo "Each case's error (relmse unless the case says otherwise) beside the error of its well-behaved yardstick"
  echo "scene and the bound its test asserts (0: the analytic answer is exact, or the case checks finiteness and"
  echo "energy only). Bounds and their one-line justifications are in tests/stiff/."
  echo
  echo "| case | error | yardstick | yardstick scene | bound |"
  echo "|---|---|---|---|---|"
  # ctest -V prefixes each output line with the test number and ": ".
  sed -n 's/^[0-9]*: //; s/^stiff-case \(.*\) error \([^ ]*\)  yardstick \([^ ]*\) (\(.*\))  bound \(.*\)$/| \1 | \2 | \3 | \4 | \5 |/p' "$log" |
    sed 's/  *|/ |/g'
} >"$tmp"
cases=$(($(grep -c '^| ' "$tmp") - 1))
if [ "$cases" -eq 0 ]; then
  echo "stiff_report.sh: no stiff-case lines in the ctest output; $out not written" >&2
  rm -f "$tmp"
  exit 1
fi
mv "$tmp" "$out"
echo "stiff_report.sh: wrote $out ($cases cases)"
