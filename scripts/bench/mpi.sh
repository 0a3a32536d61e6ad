#!/usr/bin/env bash
# fastrt-mpi against fastrt on this machine, measured side by side in one run.
#
#   scripts/bench/mpi.sh [WIDTH HEIGHT [REPEATS [OPTION...]]]
#
# Runs, interleaved, REPEATS times each (default 3): fastrt --threads 2; mpirun -np 2
# fastrt-mpi (1 master + 1 worker with 2 threads); mpirun -np 3 --oversubscribe (2 workers of
# 1 thread); every one with the OPTIONs (e.g. --spp 16). Prints median wall times (the whole
# command, start-up included), their ratios to fastrt, the start-up time (an empty 1x1
# render) beside the floor under it (mpi_empty.c: MPI_Init and MPI_Finalize only, started the
# same way and with fastrt-mpi's one-node settings), rank 0's CPU seconds and the last run's
# timelines (scripts/bench/timeline_table.py).
# The default size, 3200x2400, makes fastrt --threads 2 take about 10 s here.
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${FASTRT_BUILD_DIR:-build}
w=${1:-3200}
h=${2:-2400}
reps=${3:-3}
shift $(($# < 3 ? $# : 3))
opts=("$@")
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
# The README's command line: no binding, so a rank's threads may use every core.
mpirun=(mpirun --bind-to none)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mpicc -O2 -o "$tmp/mpi_empty" scripts/bench/mpi_empty.c

wall() {  # prints the wall seconds of "$@"
  local t0 t1
  t0=$(date +%s.%N)
  "$@" >/dev/null 2>"$tmp/err" || { cat "$tmp/err" >&2; exit 1; }
  t1=$(date +%s.%N)
  awk -v a="$t0" -v b="$t1" 'BEGIN {print b - a}'
}
median() { sort -g | awk '{a[NR]=$1} END {print (NR%2 ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2)}'; }

load0=$(cut -d' ' -f1-3 /proc/loadavg)
declare -A times
for ((i = 0; i < reps; i++)); do
  times[fastrt]+="$(wall "$build/fastrt" -q --threads 2 --width "$w" --height "$h" "${opts[@]}" -o "$tmp/a.png" --stats "$tmp/fastrt.json") "
  times[np2]+="$(wall "${mpirun[@]}" -np 2 "$build/fastrt-mpi" -q --width "$w" --height "$h" "${opts[@]}" -o "$tmp/b.png" --stats "$tmp/np2.json") "
  times[np3]+="$(wall "${mpirun[@]}" -np 3 --oversubscribe "$build/fastrt-mpi" -q --width "$w" --height "$h" "${opts[@]}" -o "$tmp/c.png" --stats "$tmp/np3.json") "
  times[start1]+="$(wall "$build/fastrt" -q --width 1 --height 1 -o "$tmp/s.png") "
  times[start2]+="$(wall "${mpirun[@]}" -np 2 "$build/fastrt-mpi" -q --width 1 --height 1 -o "$tmp/s.png") "
  # fastrt-mpi's one-node settings (src/mpi/startup.cpp), so that the floor is Open MPI's alone.
  times[empty]+="$(wall "${mpirun[@]}" -np 2 -x OMPI_MCA_pml=ob1 -x HWLOC_COMPONENTS=-pci,-linuxio "$tmp/mpi_empty") "
done
cmp -s "$tmp/a.png" "$tmp/b.png" && cmp -s "$tmp/a.png" "$tmp/c.png" || { echo "images differ" >&2; exit 1; }

med() { tr ' ' '\n' <<<"${times[$1]}" | grep . | median; }
f=$(med fastrt); m2=$(med np2); m3=$(med np3); s1=$(med start1); s2=$(med start2); e2=$(med empty)
cpu() { python3 -c "import json,sys; j=json.load(open(sys.argv[1])); f=j['master_cpu_seconds_during_frame']; p=j.get('master_png_cpu_seconds', 0.0); r=j['render_seconds']; print('%.2f (%.3f during the frame, %.1f%% of it; without the PNG %.1f%%)' % (j['master_cpu_seconds'], f, 100*f/r, 100*(f-p)/r))" "$1"; }
imb() { python3 -c "import json,sys; print(round(json.load(open(sys.argv[1]))['load_imbalance'],3))" "$1"; }
echo "default scene ${w}x${h} ${opts[*]}, median of $reps, wall seconds of the whole command; load average before: $load0"
printf '| run | median s | ratio to fastrt | rank 0 CPU s (last run) | load imbalance |\n|---|---:|---:|---:|---:|\n'
printf '| fastrt --threads 2 | %.2f | 1.000 | - | - |\n' "$f"
printf '| mpirun -np 2 fastrt-mpi | %.2f | %.3f | %s | %s |\n' "$m2" "$(awk -v a="$m2" -v b="$f" 'BEGIN {print a / b}')" "$(cpu "$tmp/np2.json")" "$(imb "$tmp/np2.json")"
printf '| mpirun -np 3 --oversubscribe fastrt-mpi | %.2f | %.3f | %s | %s |\n' "$m3" "$(awk -v a="$m3" -v b="$f" 'BEGIN {print a / b}')" "$(cpu "$tmp/np3.json")" "$(imb "$tmp/np3.json")"
printf 'start-up (1x1 image): fastrt %.3f s, mpirun -np 2 fastrt-mpi %.3f s; floor (mpirun -np 2 of an empty MPI program) %.3f s\n' "$s1" "$s2" "$e2"
printf 'ratio of -np 2 to fastrt with the floor taken off: %.3f\n' "$(awk -v a="$m2" -v b="$f" -v e="$e2" 'BEGIN {print (a - e) / b}')"
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
echo
python3 scripts/bench/timeline_table.py "fastrt --threads 2=$tmp/fastrt.json" "-np 2=$tmp/np2.json" "-np 3=$tmp/np3.json"
