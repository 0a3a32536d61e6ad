#!/bin/bash
# fastrt-movie.sbatch: render a whole movie (one scene file per frame, as VMD writes a
# trajectory) in ONE multi-node fastrt-mpi job: MPI starts once, and rank 0 loads each next
# frame while the workers render the current one.
#
#   sbatch --export=ALL,LIST=$PWD/frames.list,FASTRT_BIN=$PWD/build \
#          --nodes=8 --ntasks=9 --cpus-per-task=32 --overcommit --time=4:00:00 \
#          scripts/slurm/fastrt-movie.sbatch
#   sbatch --export=ALL,SCENES="$PWD/frames/*.dat",FRAME_RANGE=1-100x5 ... fastrt-movie.sbatch
#
# The frames: LIST, a list file (one scene per line, '#' comments, paths relative to its
# folder: fastrt-mpi --frames), or SCENES, a glob expanded in the job (sorted by name; quote
# it at submission). FRAME_RANGE selects frames (1-based: 1-100, 1-100x5, 3,5-10).
# Outputs: $OUTPUT/NAME-NNNNN.png (NNNNN the frame number, zero-padded: `ffmpeg -framerate 30
# -i NAME-%05d.png ...`, docs/cluster.md), .exr with EXR=1, one NAME.stats.json for the job
# (per-frame reports and the job's timeline), checkpoints $CHECKPOINT_DIR/NAME-NNNNN.ckpt. NAME
# is the list's file name without its extension (SCENES: the job name), or NAME=...
#
# Resuming: a frame whose PNG exists and whose checkpoint does not is skipped, and an
# interrupted frame resumes from its checkpoint, so the same job, requeued or resubmitted,
# goes on where it stopped (with any node count). NAME.settings records the frames and the
# settings: a job with other ones refuses to start (exit 2) rather than skip frames made
# with other settings. The time-limit warning (--signal=B:USR1@N) and scancel leave every
# finished frame written and the current one checkpointed (exit 3); REQUEUE_ON_TIMEOUT,
# MAX_REQUEUES and TIMEOUT_STATE work as in fastrt.sbatch (a run counts as progress when it
# finished a frame or added to a checkpoint). A bad scene stops the job before that frame
# renders (exit 2; the frames before it are written), or with KEEP_GOING=1 is reported and
# skipped. When to use this script and when fastrt-frames.sbatch's job array: docs/cluster.md.
#
#SBATCH --job-name=fastrt-movie
#SBATCH --ntasks=2
#SBATCH --cpus-per-task=2
#SBATCH --overcommit
#SBATCH --time=01:00:00
#SBATCH --signal=B:USR1@120
#SBATCH --requeue
#SBATCH --open-mode=append
#SBATCH --output=%x-%j.out

# ---------------------------------------------------------------- Settings
# The frames: a list file, or a glob of scene files (one of the two).
LIST=${LIST:-}
SCENES=${SCENES:-}
# Frames to render (fastrt-mpi --frame-range). Empty: all.
FRAME_RANGE=${FRAME_RANGE:-}
# The outputs' name. Empty: the list's file name without its extension, else the job name.
NAME=${NAME:-}
# Folder for the frames, the stats and the previews (created if missing).
OUTPUT=${OUTPUT:-${SLURM_SUBMIT_DIR:-$PWD}/renders}
# Folder that holds the fastrt-mpi binary. Empty: fastrt-mpi from PATH, else ./build.
FASTRT_BIN=${FASTRT_BIN:-}
# Extra fastrt options for every frame, split at spaces (e.g. "--width 1920 --height 1080").
FASTRT_OPTS=${FASTRT_OPTS:-}
# 1: also write NAME-NNNNN.exr.
EXR=${EXR:-0}
# 1: a bad frame is reported and skipped (the job then exits 2) instead of stopping the job.
KEEP_GOING=${KEEP_GOING:-0}
# Checkpoint folder (use a shared file system every node sees).
CHECKPOINT_DIR=${CHECKPOINT_DIR:-$OUTPUT}
# As in fastrt.sbatch: requeue after a time-limit stop (at most MAX_REQUEUES times, while runs
# make progress); otherwise wait for the limit so that SLURM records TIMEOUT.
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
prog=fastrt-movie.sbatch
where=
unit=job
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
for v in REQUEUE_ON_TIMEOUT TIMEOUT_STATE EXR KEEP_GOING; do
  case ${!v} in 0 | 1) ;; *) log "$v must be 0 or 1, not ${!v}"; exit 2 ;; esac
done
case $MAX_REQUEUES in '' | *[!0-9]*) log "MAX_REQUEUES must be a number, not $MAX_REQUEUES"; exit 2 ;; esac
if [ -n "$LIST" ] && [ -n "$SCENES" ]; then
  log "set LIST or SCENES, not both"
  exit 2
fi
scenes=()
if [ -n "$LIST" ]; then
  if [ ! -r "$LIST" ] || [ ! -f "$LIST" ]; then log "cannot read the list $LIST"; exit 2; fi
  LIST=$(readlink -f "$LIST")
elif [ -n "$SCENES" ]; then
  # The glob is expanded here, from the submit folder, and nowhere else.
  cd "${SLURM_SUBMIT_DIR:-$PWD}" || exit 2
  shopt -s nullglob
  # shellcheck disable=SC2206  # the glob is meant to expand
  scenes=($SCENES)
  shopt -u nullglob
  [ ${#scenes[@]} -gt 0 ] || { log "SCENES=$SCENES matches no file"; exit 2; }
else
  log "set LIST=/path/frames.list or SCENES='/path/frames/*.dat' (sbatch --export=ALL,LIST=...)"
  exit 2
fi
set_bin
mkdir -p "$OUTPUT" "$CHECKPOINT_DIR" || { log "cannot create $OUTPUT or $CHECKPOINT_DIR"; exit 2; }

job_name=${SLURM_JOB_NAME:-fastrt-movie}
job_id=${SLURM_JOB_ID:-$$}
if [ -z "$NAME" ]; then
  if [ -n "$LIST" ]; then
    NAME=$(basename "$LIST")
    NAME=${NAME%.*}
  else
    NAME=$job_name
  fi
fi
case $NAME in */* | *%* | '') log "NAME must be a file name without / or %, not '$NAME'"; exit 2 ;; esac
base=$OUTPUT/$NAME

# One job per NAME at a time: two would render the same frames into the same files.
lock=$base.lock
exec 9>>"$lock" || { log "cannot create $lock"; exit 2; }
if ! flock -n 9; then
  log "another job ($(head -c 100 "$lock" | tr -dc '0-9' || true)) is rendering $NAME now;" \
    "submit this one with another NAME, or wait for it (nothing was changed)"
  exit 2
fi

# What makes the frames: the scenes (names and bytes) and the settings. A frame is skipped when
# its PNG exists, so frames made from other scenes or settings must not be taken for done.
settings=$({
  if [ -n "$LIST" ]; then
    echo "list $LIST $(sha256sum <"$LIST" | cut -d' ' -f1)"
  else
    printf 'scene %s\n' "${scenes[@]}"
  fi
  echo "FASTRT_OPTS $FASTRT_OPTS"
  echo "EXR $EXR"
})
sidecar=$base.settings
existing=$(compgen -G "$base-[0-9]*.png" | head -n 1)
if [ -n "$existing" ] && [ "$(cat "$sidecar" 2>/dev/null)" != "$settings" ]; then
  if [ -e "$sidecar" ]; then
    why="made with other frames or settings (see $sidecar)"
  else
    why="not made by this script (no $sidecar)"
  fi
  log "$existing exists, $why; nothing rendered. Use another OUTPUT or NAME, or remove" \
    "$base-*.png if they are not needed"
  exit 2
fi
echo "$settings" >"$sidecar"
echo "$job_id" >"$lock"

read -r -a extra <<<"$FASTRT_OPTS"
args=()
if [ -n "$LIST" ]; then args+=(--frames "$LIST"); else args+=("${scenes[@]}"); fi
args+=(-o "$base-%05d.png" --stats "$base.stats.json" --checkpoint "$CHECKPOINT_DIR/$NAME-%05d.ckpt" --resume)
[ -n "$FRAME_RANGE" ] && args+=(--frame-range "$FRAME_RANGE")
[ "$EXR" = 1 ] && args+=(--exr "$base-%05d.exr")
[ "$KEEP_GOING" = 1 ] && args+=(--keep-going)
args+=("${extra[@]}")

ntasks=${SLURM_NTASKS:-1}
cpus=${SLURM_CPUS_PER_TASK:-1}
set_launch

# The exact command that goes on with this movie (it skips the finished frames and resumes).
resubmit_command() {
  local script exp
  script=$(scontrol show job -o "$job_id" 2>/dev/null | grep -o -m 1 'Command=[^ ]*' | cut -d= -f2-)
  [ -n "$script" ] && [ "$script" != "(null)" ] || script=scripts/slurm/fastrt-movie.sbatch
  exp="ALL,OUTPUT=$OUTPUT,FASTRT_BIN=$FASTRT_BIN"
  [ -n "$LIST" ] && exp+=",LIST=$LIST"
  [ -n "$SCENES" ] && exp+=",SCENES=$SCENES"
  [ -n "$FRAME_RANGE" ] && exp+=",FRAME_RANGE=$FRAME_RANGE"
  [ -n "$FASTRT_OPTS" ] && exp+=",FASTRT_OPTS=$FASTRT_OPTS"
  exp+=",NAME=$NAME"
  [ "$EXR" = 1 ] && exp+=",EXR=1"
  [ "$KEEP_GOING" = 1 ] && exp+=",KEEP_GOING=1"
  [ "$CHECKPOINT_DIR" != "$OUTPUT" ] && exp+=",CHECKPOINT_DIR=$CHECKPOINT_DIR"
  [ "$LAUNCHER" != srun ] && exp+=",LAUNCHER=$LAUNCHER"
  [ -n "$MODULES" ] && exp+=",MODULES=$MODULES"
  [ "$REQUEUE_ON_TIMEOUT" = 1 ] && exp+=",REQUEUE_ON_TIMEOUT=1"
  echo "sbatch -J $(shell_word "$job_name") --ntasks=$ntasks --cpus-per-task=$cpus" \
    "--export=$(shell_word "$exp") $(shell_word "$script")"
}

# Progress of the movie: finished frames, then the checkpoints' bytes.
frames_done() { compgen -G "$base-[0-9]*.png" | grep -cv '\.preview\.png$'; }
checkpoint_bytes() {
  local f total=0
  for f in "$CHECKPOINT_DIR/$NAME"-[0-9]*.ckpt; do
    [ -e "$f" ] && total=$((total + $(size_of "$f")))
  done
  echo "$total"
}

trap_stop_signals

restart=${SLURM_RESTART_COUNT:-0}
log "job $job_name ($job_id, restart $restart) on ${SLURM_JOB_NODELIST:-$(hostname)}:" \
  "1 master + $((ntasks - 1)) worker rank(s) x $cpus thread(s)"
log "${launch[*]} $bin ${args[*]}"
done_before=$(frames_done)
bytes_before=$(checkpoint_bytes)
t0=$(date +%s.%N)
run_step
t1=$(date +%s.%N)
seconds=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.2f", b - a }')

if [ "$rc" -ne 0 ] && [ -n "$got_signal" ]; then
  log "the ranks ended at $(date +%T.%3N) ($LAUNCHER exit code $rc)"
  rc=3
fi
case $rc in
  0) log "done in $seconds s: $(frames_done) frame(s) $base-NNNNN.png" ;;
  3)
    log "stopped after $seconds s (SIG${got_signal:-?}); $(frames_done) frame(s) written," \
      "the current frame's checkpoint kept in $CHECKPOINT_DIR"
    progressed=no
    if [ "$(frames_done)" -gt "$done_before" ] || [ "$(checkpoint_bytes)" -gt "$bytes_before" ]; then
      progressed=yes
    fi
    after_stop "$progressed"
    ;;
  *) log "fastrt-mpi failed with exit code $rc after $seconds s ($(frames_done) frame(s) written)" ;;
esac
exit "$rc"
