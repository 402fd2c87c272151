#!/usr/bin/env bash
# The tests: set up (Debian packages), configure and build everything (Release, warnings as errors), run ctest.
# Exits non-zero on any failure.
#   scripts/test.sh              the CI suite (ctest label "full" excluded)
#   scripts/test.sh --full       everything, including the long runs labelled "full"
#   scripts/test.sh --sanitize   the same suite built with ASan + UBSan (CMake preset "asan", folder build-asan);
#                                known reports from inside Mesa/the validation layer are suppressed by
#                                tests/sanitize/*.supp (one reason per entry); any other report fails its test
#   scripts/test.sh -- ARGS      extra arguments passed to ctest (e.g. -R Golden, or -L "cpu|scene" with --sanitize)
#   scripts/test.sh --sanitize --print-env   print the sanitizer environment as export lines and exit (no setup,
#                                no build), to run sanitizer-built tests by hand: eval "$(scripts/test.sh --sanitize --print-env)"
# Without --sanitize and without ctest ARGS (the CI run), a second stage builds the loader, runtime, ECS and
# fuzz-corpus tests (no GPU, no Embree) with ASan + UBSan in build-asan and runs them there.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

full=0
sanitize=0
print_env=0
ctest_args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --full) full=1 ;;
    --sanitize) sanitize=1 ;;
    --print-env) print_env=1 ;;
    --) shift; ctest_args+=("$@"); break ;;
    -h|--help) sed -n '2,11p' "$0"; exit 0 ;;
    *) echo "test.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done

jobs="$(nproc 2>/dev/null || echo 2)"
preset=release
build=build
# The path of a shared library named in a Vulkan manifest (ICD or layer JSON), as the loader resolves it;
# empty when the manifest or the library is missing.
manifest_library() {
  local manifest="$1" lib
  [ -f "$manifest" ] || return 0
  lib="$(sed -n 's/.*"library_path"[[:space:]]*:[[:space:]]*"\([^"]*\)".*/\1/p' "$manifest" | head -n 1)"
  case "$lib" in
    "") return 0 ;;
    /*) ;;
    */*) lib="$(dirname "$manifest")/$lib" ;;      # relative to the manifest
    *) lib="$(system_library "$lib")" ;;            # a bare name: the dynamic linker's search
  esac
  if [ -n "$lib" ] && [ -f "$lib" ]; then readlink -f "$lib"; fi
}
system_library() {
  ldconfig -p 2>/dev/null | awk -v n="$1" '$1 == n && /x86-64/ { print $NF; exit }'
}
sanitizer_env() {
  local supp="$root/tests/sanitize"
  # The Vulkan loader dlclose()s the driver (lavapipe, and LLVM with it) and the validation layer at
  # vkDestroyInstance. Both leak a few blocks (lavapipe's hold its 64 MiB pools); once they are unmapped,
  # LeakSanitizer names their frames "<unknown module>" or after whatever library is mapped at that address
  # later (libtiff, seen), so no suppression can match them. Preloading them keeps them mapped to the end (dlclose
  # only drops a reference): their frames name libvulkan_lvp.so, libLLVM-15.so and
  # libVkLayer_khronos_validation.so, which tests/sanitize/lsan.supp matches. The loader (libvulkan.so.1, a
  # DT_NEEDED of every GPU binary anyway) is preloaded first: the layer's library exports vkGetInstanceProcAddr,
  # vkEnumerateInstanceExtensionProperties & co., which would otherwise interpose on the loader's (measured:
  # vkEnumerateInstanceExtensionProperties then fails with VK_ERROR_LAYER_NOT_PRESENT).
  # libasan itself is not preloaded: every sanitizer-built binary links it as a DT_NEEDED, and none of the
  # preloaded libraries defines an allocator or a function ASan intercepts, so allocations still bind to
  # libasan (checked with LD_DEBUG=bindings); verify_asan_link_order=0 skips only ASan's check that it comes
  # first in the list. A preloaded libasan would put ASan into the uninstrumented programs the tests start
  # (cmake, ninja and g++ in the package test, xvfb-run's shell, Xvfb): LeakSanitizer reports their own leaks
  # at exit and fails them (measured: g++ exits 1, xvfb-run exits 1).
  # The preload is for ctest and the tests only (sanitized_ctest), not the build: it costs a process ≈0.2 s.
  local lib libs=()
  for lib in "$(system_library libvulkan.so.1)" \
             "$(manifest_library "/usr/share/vulkan/icd.d/lvp_icd.$(uname -m).json")" \
             "$(manifest_library /usr/share/vulkan/explicit_layer.d/VkLayer_khronos_validation.json)"; do
    if [ -n "$lib" ]; then libs+=("$(readlink -f "$lib")"); fi
  done
  case "${libs[0]:-}" in */libvulkan.so.1*) ;; *) libs=() ;; esac   # the loader first, or nothing (see above)
  sanitizer_preload="$(IFS=:; echo "${libs[*]}")"
  sanitizer_preload="$sanitizer_preload${LD_PRELOAD:+${sanitizer_preload:+:}$LD_PRELOAD}"
  # halt_on_error: the first report ends the test (and fails it); detect_leaks: LeakSanitizer at exit.
  export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:abort_on_error=0:verify_asan_link_order=0:suppressions=$supp/asan.supp${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
  export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$supp/ubsan.supp${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
}
# ctest with sanitizer_env's preload (call sanitizer_env first).
sanitized_ctest() { LD_PRELOAD="$sanitizer_preload" ctest "$@"; }
if [ $print_env -eq 1 ]; then
  if [ $sanitize -eq 1 ]; then
    sanitizer_env
    printf 'export LD_PRELOAD=%q\n' "$sanitizer_preload"
    for v in ASAN_OPTIONS LSAN_OPTIONS UBSAN_OPTIONS; do printf 'export %s=%q\n' "$v" "${!v}"; done
  fi
  exit 0
fi
scripts/setup.sh
if [ $sanitize -eq 1 ]; then
  preset=asan
  build=build-asan
  sanitizer_env
fi
cmake --preset "$preset" >/dev/null
cmake --build "$build" -j"$jobs"

labels=()
if [ $full -eq 0 ]; then labels=(-LE full); fi
if [ $sanitize -eq 1 ]; then
  sanitized_ctest --test-dir "$build" --output-on-failure -j"$jobs" "${labels[@]}" "${ctest_args[@]}"
else
  ctest --test-dir "$build" --output-on-failure -j"$jobs" "${labels[@]}" "${ctest_args[@]}"
fi

if [ $sanitize -eq 0 ] && [ ${#ctest_args[@]} -eq 0 ]; then
  echo "== the loader, runtime, ECS and fuzz-corpus tests under ASan + UBSan (build-asan)"
  sanitizer_env
  cmake --preset asan >/dev/null
  cmake --build build-asan -j"$jobs" --target ecs_tests runtime_tests scene_tests \
    fuzz_scene_json_replay fuzz_gltf_replay fuzz_settings_cli_replay
  # No Vulkan in these tests: nothing to keep mapped, so no preload.
  ctest --test-dir build-asan --output-on-failure -j"$jobs" -L '^(scene|runtime|ecs|fuzz)$'
fi
