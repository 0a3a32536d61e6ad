#!/bin/bash
# fastrt.sbatch: render one scene with fastrt-mpi across the ranks of a SLURM job.
#
#   sbatch scripts/slurm/fastrt.sbatch                                   # as it is
#   sbatch --export=ALL,SCENE=$PWD/scenes/default.json,FASTRT_OPTS="--width 3840 --height 2160" \
#          --nodes=4 --ntasks=5 --cpus-per-task=32 --time=2:00:00 scripts/slurm/fastrt.sbatch
#
# Ranks and threads come from the allocation: --ntasks ranks (rank 0 is the master, which only
# hands out tiles and writes the image; the other ranks are the workers), each worker renders
# with --cpus-per-task threads. --overcommit lets the master share a node (and its cores) with
# a worker: it uses about 1% of one core. For K nodes of C cores: --nodes=K --ntasks=K+1
# --cpus-per-task=C --overcommit. docs/cluster.md explains the choices and the numbers.
#
# Everything a user sets is in "Settings" below; each can also be given at submission with
# sbatch --export=ALL,VAR=value,... (the #SBATCH lines: with sbatch options, which win).
#
# Files (NAME is the scene's name, e.g. balls for balls.dat, default for the bundled scene;
# with sbatch -J JOB it is JOB-<scene>):
#   $OUTPUT/NAME.png (.exr with EXR=1), NAME.stats.json (timings, per-worker stats),
#   NAME.preview.png after an interruption (removed once NAME.png is written), the job log
#   %x-%j.out in the submit folder. The names carry no job id, so that a requeued or
#   resubmitted render writes the same files. The checkpoint is
#   $CHECKPOINT_DIR/NAME-KEY.ckpt, KEY a hash of the scene (path and bytes) and FASTRT_OPTS:
#   the same command resumes it, another setting starts its own. It is deleted once the image
#   is written. Two jobs of one NAME at a time: the second refuses to start (exit 2).
#
# Time limits: SLURM sends SIGUSR1 to this script N seconds before the limit
# (--signal=B:USR1@N; SLURM checks limits about every 30 s, so it comes N to N+30 s before).
# The trap below forwards it to the ranks, which flush the checkpoint and stop together (exit
# code 3). With REQUEUE_ON_TIMEOUT=1 the job then requeues itself and resumes (at most
# MAX_REQUEUES times); otherwise it waits for the limit so that SLURM records TIMEOUT
# (TIMEOUT_STATE=1) and the log says how to resubmit. scancel (SIGTERM) flushes the checkpoint
# too and never requeues. Exit codes: 0 done, 3 stopped with the checkpoint kept, 2 bad input.
#
#SBATCH --job-name=fastrt
#SBATCH --ntasks=2
#SBATCH --cpus-per-task=2
#SBATCH --overcommit
#SBATCH --time=01:00:00
#SBATCH --signal=B:USR1@120
#SBATCH --requeue
#SBATCH --open-mode=append
#SBATCH --output=%x-%j.out

# ---------------------------------------------------------------- Settings
# Scene file (.json, or a Tachyon .dat). Empty: fastrt's bundled default scene.
SCENE=${SCENE:-}
# The outputs' name. Empty: the scene's (JOB-<scene> with sbatch -J JOB).
NAME=${NAME:-}
# Folder for the images, the stats and the previews (created if missing).
OUTPUT=${OUTPUT:-${SLURM_SUBMIT_DIR:-$PWD}/renders}
# Folder that holds the fastrt-mpi binary. Empty: fastrt-mpi from PATH, else ./build.
FASTRT_BIN=${FASTRT_BIN:-}
# Extra fastrt options, split at spaces (e.g. "--width 1920 --height 1080 --spp 16 -q").
FASTRT_OPTS=${FASTRT_OPTS:-}
# 1: also write BASE.exr (linear float image).
EXR=${EXR:-0}
# Checkpoint folder (use a shared file system every node sees), or CHECKPOINT: the file.
CHECKPOINT_DIR=${CHECKPOINT_DIR:-$OUTPUT}
CHECKPOINT=${CHECKPOINT:-}
# 1: keep the checkpoint after the image is written (a resubmission then only rewrites it).
KEEP_CHECKPOINT=${KEEP_CHECKPOINT:-0}
# 1: after the time-limit warning stopped the render, requeue this job (needs --requeue),
# at most MAX_REQUEUES times, and only while a run adds tiles to the checkpoint.
REQUEUE_ON_TIMEOUT=${REQUEUE_ON_TIMEOUT:-0}
MAX_REQUEUES=${MAX_REQUEUES:-5}
# 1: after a time-limit stop that is not requeued, wait for the limit (at most N + 30 s, idle)
# so that SLURM records the job as TIMEOUT; 0: end at once, recorded as FAILED, exit code 3.
TIMEOUT_STATE=${TIMEOUT_STATE:-1}
# srun (default) or mpirun. srun needs SLURM's PMIx plugin (SRUN_MPI); mpirun needs nothing
# from SLURM but must come from the same Open MPI that fastrt-mpi was built with.
LAUNCHER=${LAUNCHER:-srun}
SRUN_MPI=${SRUN_MPI:-pmix}
# Extra launcher options (e.g. "--cpu-bind=cores" for srun, "--mca btl ^openib" for mpirun).
LAUNCHER_OPTS=${LAUNCHER_OPTS:-}
# Environment modules to load first (e.g. "openmpi/4.1 embree"); empty: none.
MODULES=${MODULES:-}
# ----------------------------------------------------------------------------

set -uo pipefail
prog=fastrt.sbatch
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
set_bin
if [ -n "$SCENE" ] && [ ! -r "$SCENE" ]; then
  log "cannot read the scene $SCENE"
  exit 2
fi
for v in REQUEUE_ON_TIMEOUT TIMEOUT_STATE KEEP_CHECKPOINT EXR; do
  case ${!v} in 0 | 1) ;; *) log "$v must be 0 or 1, not ${!v}"; exit 2 ;; esac
done
case $MAX_REQUEUES in '' | *[!0-9]*) log "MAX_REQUEUES must be a number, not $MAX_REQUEUES"; exit 2 ;; esac
mkdir -p "$OUTPUT" "$CHECKPOINT_DIR" || { log "cannot create $OUTPUT or $CHECKPOINT_DIR"; exit 2; }

job_name=${SLURM_JOB_NAME:-fastrt}
job_id=${SLURM_JOB_ID:-$$}
scene_stem=default
[ -n "$SCENE" ] && { scene_stem=$(basename "$SCENE"); scene_stem=${scene_stem%.*}; }
if [ -z "$NAME" ]; then
  NAME=$scene_stem
  [ "$job_name" = fastrt ] || NAME=$job_name-$scene_stem
fi
case $NAME in */* | '') log "NAME must be a file name, not '$NAME'"; exit 2 ;; esac
base=$OUTPUT/$NAME
# The checkpoint's key: what decides the image (fastrt-mpi checks the rest, and the build).
key=$({
  if [ -n "$SCENE" ]; then
    readlink -f "$SCENE"
    sha256sum <"$SCENE"
  fi
  printf '%s\n' "$FASTRT_OPTS"
} | sha256sum | cut -c1-12)
[ -n "$CHECKPOINT" ] || CHECKPOINT=$CHECKPOINT_DIR/$NAME-$key.ckpt

# One job per NAME at a time: a second one (a preview of the same scene) would share the
# outputs and, with the same settings, the checkpoint.
lock=$base.lock
exec 9>>"$lock" || { log "cannot create $lock"; exit 2; }
if ! flock -n 9; then
  log "another job ($(head -c 100 "$lock" | tr -dc '0-9' || true)) is rendering $base.png now;" \
    "submit this one with another job name (sbatch -J) or NAME, or wait for it (nothing was changed)"
  exit 2
fi
echo "$job_id" >"$lock"

read -r -a extra <<<"$FASTRT_OPTS"
args=()
[ -n "$SCENE" ] && args+=("$SCENE")
args+=(-o "$base.png" --stats "$base.stats.json" --checkpoint "$CHECKPOINT" --resume)
[ "$EXR" = 1 ] && args+=(--exr "$base.exr")
args+=("${extra[@]}")

ntasks=${SLURM_NTASKS:-1}
cpus=${SLURM_CPUS_PER_TASK:-1}
set_launch

# The exact command that resumes this render (resubmitted, it finds the same checkpoint).
resubmit_command() {
  local script exp
  script=$(scontrol show job -o "$job_id" 2>/dev/null | grep -o -m 1 'Command=[^ ]*' | cut -d= -f2-)
  [ -n "$script" ] && [ "$script" != "(null)" ] || script=scripts/slurm/fastrt.sbatch
  exp="ALL,OUTPUT=$OUTPUT,FASTRT_BIN=$FASTRT_BIN"
  [ -n "$SCENE" ] && exp+=",SCENE=$(readlink -f "$SCENE")"
  [ -n "$FASTRT_OPTS" ] && exp+=",FASTRT_OPTS=$FASTRT_OPTS"
  [ "$EXR" = 1 ] && exp+=",EXR=1"
  [ "$CHECKPOINT_DIR" != "$OUTPUT" ] && exp+=",CHECKPOINT_DIR=$CHECKPOINT_DIR"
  [ "$LAUNCHER" != srun ] && exp+=",LAUNCHER=$LAUNCHER"
  [ -n "$MODULES" ] && exp+=",MODULES=$MODULES"
  [ "$REQUEUE_ON_TIMEOUT" = 1 ] && exp+=",REQUEUE_ON_TIMEOUT=1"
  echo "sbatch -J $(shell_word "$job_name") --ntasks=$ntasks --cpus-per-task=$cpus" \
    "--export=$(shell_word "$exp") $(shell_word "$script")"
}

trap_stop_signals

if [ "$ntasks" -gt 1 ]; then
  layout="1 master + $((ntasks - 1)) worker rank(s) x $cpus thread(s)"
else
  layout="1 rank rendering with $cpus thread(s)"
fi
restart=${SLURM_RESTART_COUNT:-0}
log "job $job_name ($job_id, restart $restart) on ${SLURM_JOB_NODELIST:-$(hostname)}: $layout"
log "${launch[*]} $bin ${args[*]}"
checkpoint_before=$(size_of "$CHECKPOINT")
t0=$(date +%s.%N)
run_step
t1=$(date +%s.%N)
seconds=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.2f", b - a }')

# A signal that stopped the render makes the launcher exit 3 (fastrt-mpi's code) or, when
# it reports the ranks SLURM killed, something else: the checkpoint is kept in either case.
if [ "$rc" -ne 0 ] && [ -n "$got_signal" ]; then
  log "the ranks ended at $(date +%T.%3N) ($LAUNCHER exit code $rc)"
  rc=3
fi
case $rc in
  0)
    log "done in $seconds s: $base.png"
    rm -f "$base.preview.png"
    [ "$KEEP_CHECKPOINT" = 1 ] || rm -f "$CHECKPOINT"
    ;;
  3)
    log "stopped after $seconds s (SIG${got_signal:-?}); checkpoint $CHECKPOINT kept"
    progressed=no
    [ "$(size_of "$CHECKPOINT")" -gt "$checkpoint_before" ] && progressed=yes
    after_stop "$progressed"
    ;;
  *) log "fastrt-mpi failed with exit code $rc after $seconds s" ;;
esac
exit "$rc"
