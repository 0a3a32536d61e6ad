#!/usr/bin/env bash
# Renders one corpus with two builds and compares the results byte for byte: the check that a
# refactoring changed no bit. Images (PNG, EXR, heat map), ray counts from --stats, exit codes
# and the one-line messages for every bad scene must all be equal.
#
#   scripts/compare_builds.sh OLD_BUILD_DIR NEW_BUILD_DIR [WORK_DIR]
#
# OLD_BUILD_DIR is typically a build of the commit before the change (git worktree add
# ../before HEAD~1 && cmake -S ../before -B ../before/build -G Ninja && cmake --build ...).
# Uses Tachyon's example scenes (tachyon-doc) and ../shared/vmd-real when present.
set -uo pipefail
cd "$(dirname "$0")/.."
if [ $# -lt 2 ]; then
  echo "usage: $0 OLD_BUILD_DIR NEW_BUILD_DIR [WORK_DIR]" >&2
  exit 2
fi
old=$(realpath "$1")
new=$(realpath "$2")
work=${3:-$(mktemp -d)}
root=$(pwd)
tachyon=/usr/share/doc/tachyon/examples/scenes
vmd="$root/../shared/vmd-real"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

render_corpus() {  # build_dir out_dir
  local b=$1 o=$2
  mkdir -p "$o"
  : > "$o/exit-codes.txt"
  r() {  # name, then fastrt's arguments
    local name=$1
    shift
    "$b/fastrt" "$@" -q -o "$o/$name.png" --stats "$o/$name.stats.json" > /dev/null 2> "$o/$name.err"
    echo "$name $?" >> "$o/exit-codes.txt"
    # The ray counts decide the bits; times do not.
    python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print(json.dumps(d['rays'], sort_keys=True), d['refined_pixels'])" \
      "$o/$name.stats.json" > "$o/$name.rays" 2> /dev/null
    rm -f "$o/$name.stats.json"
  }
  r default --width 320 --height 240
  r default_naive --width 200 --height 150 --sampling naive --spp 4
  r default_outputs --width 200 --height 150 --exr "$o/default_outputs.exr" --heatmap "$o/default_heat.png"
  r soft scenes/soft_shadows.json --width 240 --height 180
  r soft_flags scenes/soft_shadows.json --width 120 --height 90 --shadow-probes 9 --aa-threshold 0.05 \
    --aa-noise-sigmas 0 --aa-corner-weight 0.5 --corner-sample-factor 2 --shadow-samples 4 --seed 5
  r high_frequency scenes/high_frequency.json --width 240 --height 180
  r tachyon_look scenes/tachyon_look.json --width 240 --height 180
  for f in tests/scenes/good/*.json tests/scenes/stiff/*.json; do
    r "$(basename "$f" .json)" "$f" --width 96 --height 72
  done
  r tiles scenes/soft_shadows.json --width 150 --height 150 --tile-rows 7 --tile-cols 13 --threads 1
  if [ -d "$tachyon" ]; then
    for s in balls teapot tetra dna lattice trypsin4pti 820spheres; do
      r "tachyon_$s" "$tachyon/$s.dat" --width 200 --height 200
    done
    r tachyon_balls_soft "$tachyon/balls.dat" --width 200 --height 200 --soft-shadows
    for f in "$tachyon"/*.dat; do
      r "tachyon_lenient_$(basename "$f" .dat)" "$f" --width 64 --height 64 --lenient
    done
  fi
  for f in "$vmd"/*.dat; do
    [ -f "$f" ] && r "vmd_$(basename "$f" .dat)" "$f" --width 240 --height 180 --lenient
  done
  if [ -x "$b/fastrt-mpi" ]; then
    mpirun --oversubscribe --bind-to none -np 3 "$b/fastrt-mpi" --width 200 --height 150 -q \
      -o "$o/mpi3.png" 2> "$o/mpi3.err"
    echo "mpi3 $?" >> "$o/exit-codes.txt"
  fi
  : > "$o/bad-messages.txt"
  for f in tests/scenes/bad/* tests/bad_tachyon/*; do
    [ -f "$f" ] || continue
    "$b/fastrt" "$f" -q -o "$o/bad.png" 2>> "$o/bad-messages.txt"
    local code=$?
    echo "$(basename "$f") exit $code" >> "$o/bad-messages.txt"
  done
}

echo "compare_builds: rendering with $old" >&2
render_corpus "$old" "$work/old"
echo "compare_builds: rendering with $new" >&2
render_corpus "$new" "$work/new"

same=0
different=0
for f in "$work"/old/*.png "$work"/old/*.exr "$work"/old/*.rays "$work"/old/*.err \
         "$work"/old/exit-codes.txt "$work"/old/bad-messages.txt; do
  [ -f "$f" ] || continue
  if cmp -s "$f" "$work/new/$(basename "$f")"; then
    same=$((same + 1))
  else
    echo "differs: $(basename "$f")"
    different=$((different + 1))
  fi
done
echo "compare_builds: $same files identical, $different different (outputs in $work)"
[ "$different" = 0 ]
