#!/bin/bash
# fastrt-frames.sbatch: a job array that renders a list of scenes (animation frames, a
# parameter sweep), one array task per entry, each with its own image, stats and checkpoint.
#
#   LIST=frames.txt
#   sbatch --array=1-$(grep -cvE '^[[:space:]]*(#|$)' $LIST) \
#          --export=ALL,LIST=$PWD/$LIST scripts/slurm/fastrt-frames.sbatch
#   # at most 8 at a time: --array=1-240%8; only some again: --array=3,17-20
#
# The list: one entry per line, "SCENE [extra fastrt options]"; blank lines and lines starting
# with # do not count. SCENE is a .json file (relative paths are taken from the list's folder)
# or "-" for fastrt's bundled default scene. Task N (1-based) renders entry N, e.g.
#     frames/f0001.json
#     frames/f0002.json
#     - --spp 4 --shadow-samples 4
#     - --spp 16 --shadow-samples 16
# Outputs: $OUTPUT/<job name>-NNNN.png (.exr with EXR=1, .stats.json), NNNN = task id,
# zero-padded for video tools (ffmpeg -i <name>-%04d.png). They carry no job id, so that a
# resubmitted task (a failed or timed-out frame) writes the same file and resumes its
# checkpoint $CHECKPOINT_DIR/<job name>-NNNN.ckpt. Keep one job name per list.
#
# Each task is an ordinary fastrt-mpi job (see fastrt.sbatch): with --ntasks=1 the one rank
# renders with --cpus-per-task threads; more tasks per frame give a master plus workers.
# The time-limit warning and scancel make the task checkpoint and exit 3.
#
#SBATCH --job-name=fastrt-frames
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=2
#SBATCH --time=01:00:00
#SBATCH --signal=B:USR1@120
#SBATCH --requeue
#SBATCH --open-mode=append
#SBATCH --output=%x-%A_%a.out

# ---------------------------------------------------------------- Settings
# The list file (required).
LIST=${LIST:-}
# Folder for the images, stats and previews (created if missing).
OUTPUT=${OUTPUT:-${SLURM_SUBMIT_DIR:-$PWD}/renders}
# Folder that holds fastrt-mpi. Empty: fastrt-mpi from PATH, else ./build.
FASTRT_BIN=${FASTRT_BIN:-}
# Options for every entry (each line's own options come after them, and win).
FASTRT_OPTS=${FASTRT_OPTS:-}
# 1: also write NNNN.exr.
EXR=${EXR:-0}
# Checkpoint folder (a shared file system).
CHECKPOINT_DIR=${CHECKPOINT_DIR:-$OUTPUT}
# 1: a task whose image exists and has no checkpoint left does nothing (cheap re-runs).
SKIP_DONE=${SKIP_DONE:-0}
# srun (default) or mpirun; see fastrt.sbatch.
LAUNCHER=${LAUNCHER:-srun}
SRUN_MPI=${SRUN_MPI:-pmix}
LAUNCHER_OPTS=${LAUNCHER_OPTS:-}
# Environment modules to load first; empty: none.
MODULES=${MODULES:-}
# ----------------------------------------------------------------------------

set -uo pipefail
log() { echo "fastrt-frames.sbatch: $*" >&2; }

if [ -n "$MODULES" ]; then
  # shellcheck disable=SC2086  # a list of modules
  module load $MODULES || { log "module load $MODULES failed"; exit 2; }
fi
[ -n "$LIST" ] || { log "set LIST (sbatch --export=ALL,LIST=/path/list.txt --array=1-N ...)"; exit 2; }
[ -r "$LIST" ] || { log "cannot read the list $LIST"; exit 2; }
task=${SLURM_ARRAY_TASK_ID:-}
[ -n "$task" ] || { log "not an array task: submit with sbatch --array=1-N (N entries in $LIST)"; exit 2; }
if [ -z "$FASTRT_BIN" ]; then
  if command -v fastrt-mpi >/dev/null 2>&1; then
    FASTRT_BIN=$(dirname "$(command -v fastrt-mpi)")
  else
    FASTRT_BIN=${SLURM_SUBMIT_DIR:-$PWD}/build
  fi
fi
bin=$FASTRT_BIN/fastrt-mpi
[ -x "$bin" ] || { log "no fastrt-mpi in $FASTRT_BIN (set FASTRT_BIN)"; exit 2; }

entry=$(grep -vE '^[[:space:]]*(#|$)' "$LIST" | sed -n "${task}p")
[ -n "$entry" ] || { log "$LIST has no entry $task"; exit 2; }
read -r -a words <<<"$entry"
scene=${words[0]}
case $scene in
  -) scene= ;;
  /*) ;;
  *) scene=$(cd "$(dirname "$LIST")" && pwd)/$scene ;;
esac
if [ -n "$scene" ] && [ ! -r "$scene" ]; then
  log "entry $task: cannot read the scene $scene"
  exit 2
fi
mkdir -p "$OUTPUT" "$CHECKPOINT_DIR" || { log "cannot create $OUTPUT or $CHECKPOINT_DIR"; exit 2; }

job_name=${SLURM_JOB_NAME:-fastrt-frames}
frame=$(printf %04d "$task")
base=$OUTPUT/$job_name-$frame
checkpoint=$CHECKPOINT_DIR/$job_name-$frame.ckpt
if [ "$SKIP_DONE" = 1 ] && [ -s "$base.png" ] && [ ! -e "$checkpoint" ]; then
  log "entry $task: $base.png exists; skipped (SKIP_DONE=1)"
  exit 0
fi

read -r -a common <<<"$FASTRT_OPTS"
args=()
[ -n "$scene" ] && args+=("$scene")
args+=(-o "$base.png" --stats "$base.stats.json" --checkpoint "$checkpoint" --resume)
[ "$EXR" = 1 ] && args+=(--exr "$base.exr")
args+=("${common[@]}" "${words[@]:1}")

ntasks=${SLURM_NTASKS:-1}
cpus=${SLURM_CPUS_PER_TASK:-1}
read -r -a launcher_opts <<<"$LAUNCHER_OPTS"
case $LAUNCHER in
  srun) launch=(srun --mpi="$SRUN_MPI" --ntasks="$ntasks" --cpus-per-task="$cpus" --kill-on-bad-exit=1) ;;
  mpirun) launch=(mpirun -np "$ntasks" --bind-to none) ;;
  *) log "LAUNCHER must be srun or mpirun, not $LAUNCHER"; exit 2 ;;
esac
launch+=("${launcher_opts[@]}")

got_signal=
signals=0
# shellcheck disable=SC2317  # called by the traps
on_signal() {
  got_signal=$1
  signals=$((signals + 1))
  log "got SIG$1 at $(date +%T.%3N); asking the ranks to checkpoint and stop"
  [ -n "${step:-}" ] && kill -s "$1" "$step" 2>/dev/null
}
trap 'on_signal USR1' USR1
trap 'on_signal TERM' TERM
trap 'on_signal INT' INT

log "task $task of job ${SLURM_ARRAY_JOB_ID:-?}: ${launch[*]} $bin ${args[*]}"
"${launch[@]}" "$bin" "${args[@]}" &
step=$!
while :; do
  seen=$signals
  wait "$step"
  rc=$?
  [ "$seen" = "$signals" ] && break
done
[ "$rc" -ne 0 ] && [ -n "$got_signal" ] && rc=3
case $rc in
  0) log "entry $task done: $base.png"; rm -f "$checkpoint" ;;
  3) log "entry $task stopped (SIG${got_signal:-?}) at $(date +%T.%3N); resubmit --array=$task to resume" ;;
  *) log "entry $task: fastrt-mpi failed with exit code $rc" ;;
esac
exit "$rc"
