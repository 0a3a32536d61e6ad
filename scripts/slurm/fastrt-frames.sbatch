#!/bin/bash
# fastrt-frames.sbatch: a job array that renders a list of scenes (animation frames, a
# parameter sweep), one array task per entry, each with its own image, stats and checkpoint.
#
#   LIST=frames.txt
#   sbatch --array=1-$(grep -cvE '^[[:space:]]*(#|$)' $LIST) \
#          --export=ALL,LIST=$PWD/$LIST,FASTRT_BIN=$PWD/build scripts/slurm/fastrt-frames.sbatch
#   # at most 8 at a time: --array=1-240%8; only some again: --array=3,17-20
#
# The list: one entry per line, "SCENE [extra fastrt options]"; blank lines and lines starting
# with # do not count. SCENE is a .json or a Tachyon .dat file (relative paths are taken from
# the list's folder) or "-" for fastrt's bundled default scene. Task N (1-based) renders entry N,
#     frames/f0001.json
#     frames/f0002.json
#     - --spp 4 --shadow-samples 4
#     - --spp 16 --shadow-samples 16
# Outputs: $OUTPUT/NAME-NNNN.png (.exr with EXR=1, .stats.json), NAME = the list's file name
# without its extension (frames for frames.txt), NNNN = task id, zero-padded for video tools
# (ffmpeg -i frames-%04d.png). They carry no job id, so that a resubmitted task (a failed or
# timed-out frame) writes the same file and resumes its checkpoint
# $CHECKPOINT_DIR/NAME-NNNN.ckpt. NAME-NNNN.settings records which list, entry and settings
# made the frame: a task whose outputs came from another list or other settings refuses to
# start (exit 2) instead of overwriting them.
#
# Each task is an ordinary fastrt-mpi job (see fastrt.sbatch): with --ntasks=1 the one rank
# renders with --cpus-per-task threads; more tasks per frame give a master plus workers.
# The time-limit warning and scancel make the task checkpoint and exit 3; REQUEUE_ON_TIMEOUT,
# MAX_REQUEUES and TIMEOUT_STATE work as in fastrt.sbatch.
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
# The outputs' name. Empty: the list's file name without its extension.
NAME=${NAME:-}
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
# 1: a task whose image exists from this list's entry and settings, with no checkpoint left,
# does nothing (cheap re-runs).
SKIP_DONE=${SKIP_DONE:-0}
# As in fastrt.sbatch: requeue after a time-limit stop (at most MAX_REQUEUES times, while runs
# add tiles); otherwise wait for the limit so that SLURM records TIMEOUT.
REQUEUE_ON_TIMEOUT=${REQUEUE_ON_TIMEOUT:-0}
MAX_REQUEUES=${MAX_REQUEUES:-5}
TIMEOUT_STATE=${TIMEOUT_STATE:-1}
# srun (default) or mpirun; see fastrt.sbatch.
LAUNCHER=${LAUNCHER:-srun}
SRUN_MPI=${SRUN_MPI:-pmix}
LAUNCHER_OPTS=${LAUNCHER_OPTS:-}
# Environment modules to load first; empty: none.
MODULES=${MODULES:-}
# ----------------------------------------------------------------------------

set -uo pipefail
prog=fastrt-frames.sbatch
where=
unit=task
log() { echo "$prog: $*" >&2; }

# The functions the fastrt job scripts share (fastrt-slurm-lib.sh). SLURM runs a copy of this
# script from its spool folder, so the file is looked for beside the submitted script
# (scontrol's Command=; the first line: an array's last task has the array's own id, whose
# record lists every task), beside this file, then in the submit folder's scripts/slurm/.
find_lib() {
  local cmd='' d
  [ -n "${SLURM_JOB_ID:-}" ] &&
    cmd=$(scontrol show job -o "$SLURM_JOB_ID" 2>/dev/null | grep -o -m 1 'Command=[^ ]*' | cut -d= -f2-)
  for d in "${FASTRT_SLURM_LIB_DIR:-}" "${cmd:+$(dirname "$cmd")}" "$(dirname "$0")" \
    "${SLURM_SUBMIT_DIR:-$PWD}/scripts/slurm"; do
    [ -n "$d" ] && [ -r "$d/fastrt-slurm-lib.sh" ] && { echo "$d/fastrt-slurm-lib.sh"; return 0; }
  done
  return 1
}
lib=$(find_lib) || { log "cannot find fastrt-slurm-lib.sh (set FASTRT_SLURM_LIB_DIR=/folder/with/it)"; exit 2; }
# shellcheck source=fastrt-slurm-lib.sh
. "$lib"

if [ -n "$MODULES" ]; then
  # shellcheck disable=SC2086  # a list of modules
  module load $MODULES || { log "module load $MODULES failed"; exit 2; }
fi
[ -n "$LIST" ] || { log "set LIST (sbatch --export=ALL,LIST=/path/list.txt,FASTRT_BIN=/path/build --array=1-N ...)"; exit 2; }
if [ ! -r "$LIST" ] || [ ! -f "$LIST" ]; then log "cannot read the list $LIST"; exit 2; fi
LIST=$(readlink -f "$LIST")
entries=$(grep -cvE '^[[:space:]]*(#|$)' "$LIST")
task=${SLURM_ARRAY_TASK_ID:-}
[ -n "$task" ] || { log "not an array task: submit with sbatch --array=1-$entries ($entries entries in $LIST)"; exit 2; }
case $task in
  *[!0-9]* | 0*) log "array task $task: entries are numbered from 1 (sbatch --array=1-$entries for $LIST)"; exit 2 ;;
esac
for v in REQUEUE_ON_TIMEOUT TIMEOUT_STATE SKIP_DONE EXR; do
  case ${!v} in 0 | 1) ;; *) log "$v must be 0 or 1, not ${!v}"; exit 2 ;; esac
done
case $MAX_REQUEUES in '' | *[!0-9]*) log "MAX_REQUEUES must be a number, not $MAX_REQUEUES"; exit 2 ;; esac
set_bin
where="entry $task: "

entry=$(grep -vE '^[[:space:]]*(#|$)' "$LIST" | sed -n "${task}p")
[ -n "$entry" ] || { log "$LIST has no entry $task (it has $entries)"; exit 2; }
read -r -a words <<<"$entry"
scene=${words[0]}
case $scene in
  -) scene= ;;
  /*) ;;
  *) scene=$(dirname "$LIST")/$scene ;;
esac
if [ -n "$scene" ] && [ ! -r "$scene" ]; then
  log "entry $task: cannot read the scene $scene"
  exit 2
fi
mkdir -p "$OUTPUT" "$CHECKPOINT_DIR" || { log "cannot create $OUTPUT or $CHECKPOINT_DIR"; exit 2; }

if [ -z "$NAME" ]; then
  NAME=$(basename "$LIST")
  NAME=${NAME%.*}
fi
case $NAME in */* | '') log "NAME must be a file name, not '$NAME'"; exit 2 ;; esac
job_name=${SLURM_JOB_NAME:-fastrt-frames}
frame=$(printf %04d "$task")
base=$OUTPUT/$NAME-$frame
checkpoint=$CHECKPOINT_DIR/$NAME-$frame.ckpt

# One task per frame at a time (two arrays of one list, or a re-run while the first runs).
lock=$base.lock
exec 9>>"$lock" || { log "cannot create $lock"; exit 2; }
if ! flock -n 9; then
  log "entry $task: another job ($(head -c 100 "$lock" | tr -dc '0-9_' || true)) is rendering" \
    "$base.png now; nothing was changed"
  exit 2
fi

# What made this frame: the list, the entry, the settings and the scene's bytes. Outputs made
# by anything else are not overwritten.
settings=$({
  echo "list $LIST"
  echo "entry $task: $entry"
  echo "FASTRT_OPTS $FASTRT_OPTS"
  echo "EXR $EXR"
  [ -z "$scene" ] || echo "scene $(sha256sum <"$scene" | cut -d' ' -f1)"
})
sidecar=$base.settings
existing=()
for f in "$base.png" "$base.exr" "$base.stats.json" "$base.preview.png" "$checkpoint"; do
  [ -e "$f" ] && existing+=("$f")
done
if [ ${#existing[@]} -gt 0 ] && [ "$(cat "$sidecar" 2>/dev/null)" != "$settings" ]; then
  if [ -e "$sidecar" ]; then
    why="made by $(head -n 2 "$sidecar" | tr '\n' ' ')with other settings or another list"
  else
    why="not made by this script (no $sidecar)"
  fi
  log "entry $task: ${existing[0]} exists, $why; not overwritten." \
    "Use another OUTPUT or NAME for this list, or remove those files if they are not needed"
  exit 2
fi
if [ "$SKIP_DONE" = 1 ] && [ -s "$base.png" ] && [ ! -e "$checkpoint" ]; then
  log "entry $task: $base.png exists from this entry and settings; skipped (SKIP_DONE=1)"
  exit 0
fi
echo "$settings" >"$sidecar"
echo "${SLURM_ARRAY_JOB_ID:-$$}_$task" >"$lock"

read -r -a common <<<"$FASTRT_OPTS"
args=()
[ -n "$scene" ] && args+=("$scene")
args+=(-o "$base.png" --stats "$base.stats.json" --checkpoint "$checkpoint" --resume)
[ "$EXR" = 1 ] && args+=(--exr "$base.exr")
args+=("${common[@]}" "${words[@]:1}")

ntasks=${SLURM_NTASKS:-1}
cpus=${SLURM_CPUS_PER_TASK:-1}
set_launch

# The exact command that renders this entry again (it resumes its checkpoint).
resubmit_command() {
  local script exp
  script=$(scontrol show job -o "${SLURM_JOB_ID:-}" 2>/dev/null | grep -o -m 1 'Command=[^ ]*' | cut -d= -f2-)
  [ -n "$script" ] && [ "$script" != "(null)" ] || script=scripts/slurm/fastrt-frames.sbatch
  exp="ALL,LIST=$LIST,OUTPUT=$OUTPUT,FASTRT_BIN=$FASTRT_BIN"
  [ -n "$FASTRT_OPTS" ] && exp+=",FASTRT_OPTS=$FASTRT_OPTS"
  [ "$EXR" = 1 ] && exp+=",EXR=1"
  [ "$CHECKPOINT_DIR" != "$OUTPUT" ] && exp+=",CHECKPOINT_DIR=$CHECKPOINT_DIR"
  [ "$NAME" != "$(basename "${LIST%.*}")" ] && exp+=",NAME=$NAME"
  [ "$LAUNCHER" != srun ] && exp+=",LAUNCHER=$LAUNCHER"
  [ -n "$MODULES" ] && exp+=",MODULES=$MODULES"
  [ "$REQUEUE_ON_TIMEOUT" = 1 ] && exp+=",REQUEUE_ON_TIMEOUT=1"
  echo "sbatch --array=$task -J $(shell_word "$job_name") --ntasks=$ntasks" \
    "--cpus-per-task=$cpus --export=$(shell_word "$exp") $(shell_word "$script")"
}

trap_stop_signals

restart=${SLURM_RESTART_COUNT:-0}
log "task $task of job ${SLURM_ARRAY_JOB_ID:-?} (restart $restart): ${launch[*]} $bin ${args[*]}"
checkpoint_before=$(size_of "$checkpoint")
run_step
[ "$rc" -ne 0 ] && [ -n "$got_signal" ] && rc=3
case $rc in
  0)
    log "entry $task done: $base.png"
    rm -f "$checkpoint" "$base.preview.png"
    ;;
  3)
    log "entry $task stopped (SIG${got_signal:-?}) at $(date +%T.%3N); checkpoint $checkpoint kept"
    progressed=no
    [ "$(size_of "$checkpoint")" -gt "$checkpoint_before" ] && progressed=yes
    after_stop "$progressed"
    ;;
  *) log "entry $task: fastrt-mpi failed with exit code $rc" ;;
esac
exit "$rc"
