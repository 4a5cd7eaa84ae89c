#!/usr/bin/env bash
# Builds one libFuzzer target (fuzz/, docs/reliability.md) with clang-14, ASan and UBSan into
# build-fuzz/, seeds its corpus from the sample models and the project's own assets, and runs it.
#
#   scripts/fuzz.sh TARGET [SECONDS [LIBFUZZER_FLAGS...]]
#       TARGET: gltf glb image environment script draco (or "list")
#   scripts/fuzz.sh gltf 3600 -fork=1 -ignore_crashes=1 -ignore_ooms=1 -ignore_timeouts=1
#       a campaign that keeps going after a finding (each one still written to findings/)
#
# SECONDS (default 3600) bounds the run. The corpus grows in build-fuzz/corpus/TARGET and is kept
# between runs; each finding (crash, leak, UB, a hang past 10 s, memory past 2 GiB) is written to
# build-fuzz/findings/TARGET/. Once fixed, a finding is kept as a regression case in
# tests/fuzz-cases/ (FuzzRegressionTest loads it with the normal build).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
targets=(gltf glb image environment script draco)
target="${1:-}"
seconds="${2:-3600}"
extra=("${@:3}")
if [ "$target" = "list" ] || [ -z "$target" ]; then
    echo "fuzz targets: ${targets[*]}"
    [ -n "$target" ] && exit 0
    echo "usage: scripts/fuzz.sh TARGET [SECONDS]" >&2
    exit 2
fi
if [[ ! " ${targets[*]} " =~ " $target " ]]; then
    echo "fuzz.sh: unknown target '$target' (targets: ${targets[*]})" >&2
    exit 2
fi

"$root/scripts/install-deps.sh" --fuzz
build="${FUZZ_BUILD_DIR:-$root/build-fuzz}"
if [ ! -f "$build/CMakeCache.txt" ]; then
    CC=clang-14 CXX=clang++-14 cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
        -DNACRE_FUZZ=ON -DNACRE_BUILD_TESTS=OFF -DNACRE_BUILD_BENCH=OFF
fi
cmake --build "$build" --target "fuzz-$target" --parallel "$(nproc)"

# Seeds: copied once into the corpus folder (libFuzzer adds what it finds there).
assets="$root/../shared/assets"
corpus="$build/corpus/$target"
findings="$build/findings/$target"
mkdir -p "$corpus" "$findings"
seed() { # files...: into the corpus, named by content so that reruns do not duplicate them
    for f in "$@"; do
        [ -f "$f" ] || continue
        [ "$(stat -c %s "$f")" -le $((4 * 1024 * 1024)) ] || continue # libFuzzer's -max_len is far below
        cp -n "$f" "$corpus/seed-$(sha1sum "$f" | cut -c1-16)"
    done
}
if [ -z "$(ls -A "$corpus")" ]; then
    shopt -s nullglob globstar
    case "$target" in
        gltf) seed "$assets"/gltf/*/glTF-Embedded/*.gltf "$root"/assets/**/*.gltf ;;
        glb) seed "$assets"/gltf/*/glTF-Binary/*.glb "$assets"/gltf/*/glTF-Draco/*.glb ;;
        image) seed "$assets"/gltf/*/glTF/*.png "$assets"/gltf/*/glTF/*.jpg "$root"/assets/**/*.png ;;
        environment) # each HDR made small (64x32) by oiiotool, as Radiance HDR and as OpenEXR
            small="$build/seed-maps"
            mkdir -p "$small"
            for hdr in "$assets"/hdr/*.hdr; do
                base="$small/$(basename "$hdr" .hdr)"
                oiiotool "$hdr" --resize 64x32 -o "$base.hdr" && oiiotool "$base.hdr" -d half -o "$base.exr"
            done
            seed "$small"/* ;;
        script) seed "$root"/fuzz/seeds/script/* ;;
        draco) # the Draco streams of the Draco sample models, each behind a first byte of 0
            for glb in "$assets"/gltf/*/glTF-Draco/*.glb; do
                python3 "$root/fuzz/draco_streams.py" "$glb" "$corpus" || true
            done ;;
    esac
    for case in "$root/tests/fuzz-cases/$target"/*; do seed "$case"; done
fi
echo "fuzz.sh: $target for ${seconds}s, corpus $(ls "$corpus" | wc -l) files, findings in $findings"

dict=()
case "$target" in
    gltf | glb) dict=(-dict="$root/fuzz/gltf.dict") ;;
    script) dict=(-dict="$root/fuzz/script.dict") ;;
esac
# Mesa is never loaded (no GL here); fuzz/lsan.supp holds the leaks found inside Debian's libraries,
# each explained. Any other leak is ours. fast_unwind_on_malloc=0: OpenImageIO is built without frame
# pointers, so a leak's stack is only complete (and its suppression only matches) with the slow unwinder.
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=1:fast_unwind_on_malloc=0}"
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$root/fuzz/lsan.supp:print_suppressions=0}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
cd "$findings"
exec "$build/bin/fuzz-$target" "$corpus" "${dict[@]}" -max_total_time="$seconds" -timeout=10 \
    -rss_limit_mb=2048 -malloc_limit_mb=2048 -max_len=1048576 -print_final_stats=1 \
    -artifact_prefix="$findings/" "${extra[@]}"
