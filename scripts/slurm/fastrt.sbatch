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
# a worker: it uses about 1-2% of one core. For K nodes of C cores: --nodes=K --ntasks=K+1
# --cpus-per-task=C --overcommit. docs/cluster.md explains the choices and the numbers.
#
# Everything a user sets is in "Settings" below; each can also be given at submission with
# sbatch --export=ALL,NAME=value,... (the #SBATCH lines: with sbatch options, which win).
#
# Files (BASE is the job name and id, e.g. fastrt-1234):
#   $OUTPUT/BASE.png (.exr with EXR=1), BASE.stats.json (timings, per-worker stats),
#   BASE.preview.png after an interruption, the job log %x-%j.out in the submit folder.
#   The checkpoint is named from the job NAME and the scene, not the job id:
#   $CHECKPOINT_DIR/<job name>-<scene>.ckpt, so that a requeued job (same id) AND a job
#   resubmitted with the same name and scene (new id) both resume it. Give concurrent renders
#   of one scene different job names (sbatch -J). It is deleted once the image is written.
#
# Time limits: SLURM sends SIGUSR1 to this script SIGNAL_LEAD seconds before the limit
# (--signal=B:USR1@N; SLURM checks limits about every 30 s, so it comes N-30 to N s before).
# The trap below forwards it to the ranks, which flush the checkpoint and stop with exit code
# 3; with REQUEUE_ON_TIMEOUT=1 the job then requeues itself and resumes, otherwise resubmit it
# (same name and scene) and it resumes. scancel (SIGTERM) flushes the checkpoint too, and
# never requeues. Exit codes: 0 done, 3 stopped with the checkpoint kept, 2 bad input.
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
# Scene file (.json). Empty: fastrt's bundled default scene.
SCENE=${SCENE:-}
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
# 1: after the time-limit warning stopped the render, requeue this job (needs --requeue).
REQUEUE_ON_TIMEOUT=${REQUEUE_ON_TIMEOUT:-0}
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
log() { echo "fastrt.sbatch: $*" >&2; }

if [ -n "$MODULES" ]; then
  # shellcheck disable=SC2086  # a list of modules
  module load $MODULES || { log "module load $MODULES failed"; exit 2; }
fi
if [ -z "$FASTRT_BIN" ]; then
  if command -v fastrt-mpi >/dev/null 2>&1; then
    FASTRT_BIN=$(dirname "$(command -v fastrt-mpi)")
  else
    FASTRT_BIN=${SLURM_SUBMIT_DIR:-$PWD}/build
  fi
fi
bin=$FASTRT_BIN/fastrt-mpi
[ -x "$bin" ] || { log "no fastrt-mpi in $FASTRT_BIN (set FASTRT_BIN)"; exit 2; }
if [ -n "$SCENE" ] && [ ! -r "$SCENE" ]; then
  log "cannot read the scene $SCENE"
  exit 2
fi
mkdir -p "$OUTPUT" "$CHECKPOINT_DIR" || { log "cannot create $OUTPUT or $CHECKPOINT_DIR"; exit 2; }

job_name=${SLURM_JOB_NAME:-fastrt}
job_id=${SLURM_JOB_ID:-$$}
base=$OUTPUT/$job_name-$job_id
scene_stem=default
[ -n "$SCENE" ] && { scene_stem=$(basename "$SCENE"); scene_stem=${scene_stem%.*}; }
[ -n "$CHECKPOINT" ] || CHECKPOINT=$CHECKPOINT_DIR/$job_name-$scene_stem.ckpt

read -r -a extra <<<"$FASTRT_OPTS"
args=()
[ -n "$SCENE" ] && args+=("$SCENE")
args+=(-o "$base.png" --stats "$base.stats.json" --checkpoint "$CHECKPOINT" --resume)
[ "$EXR" = 1 ] && args+=(--exr "$base.exr")
args+=("${extra[@]}")

ntasks=${SLURM_NTASKS:-1}
cpus=${SLURM_CPUS_PER_TASK:-1}
read -r -a launcher_opts <<<"$LAUNCHER_OPTS"
case $LAUNCHER in
  srun)
    # SLURM 22.05's srun no longer takes --cpus-per-task from the job: pass it on.
    launch=(srun --mpi="$SRUN_MPI" --ntasks="$ntasks" --cpus-per-task="$cpus" --kill-on-bad-exit=1)
    ;;
  mpirun)
    # Open MPI's mpirun reads the allocation itself (and starts its daemons through SLURM).
    # --bind-to none: with 2 ranks or fewer per node it would pin each rank to ONE core.
    # Threads per rank still come from SLURM_CPUS_PER_TASK, which mpirun passes on.
    launch=(mpirun -np "$ntasks" --bind-to none)
    ;;
  *) log "LAUNCHER must be srun or mpirun, not $LAUNCHER"; exit 2 ;;
esac
launch+=("${launcher_opts[@]}")

# Forward the time-limit warning (USR1) and scancel's TERM to the launcher, which passes it to
# every rank; remember which one came.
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

if [ "$ntasks" -gt 1 ]; then
  layout="1 master + $((ntasks - 1)) worker rank(s) x $cpus thread(s)"
else
  layout="1 rank rendering with $cpus thread(s)"
fi
log "job $job_name ($job_id, restart ${SLURM_RESTART_COUNT:-0}) on ${SLURM_JOB_NODELIST:-$(hostname)}: $layout"
log "${launch[*]} $bin ${args[*]}"
t0=$(date +%s.%N)
"${launch[@]}" "$bin" "${args[@]}" &
step=$!
# wait returns early whenever a trapped signal arrives: wait again until the step has ended.
while :; do
  seen=$signals
  wait "$step"
  rc=$?
  [ "$seen" = "$signals" ] && break
done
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
    [ "$KEEP_CHECKPOINT" = 1 ] || rm -f "$CHECKPOINT"
    ;;
  3)
    log "stopped after $seconds s (SIG${got_signal:-?}); checkpoint $CHECKPOINT kept"
    if [ "$got_signal" = USR1 ] && [ "$REQUEUE_ON_TIMEOUT" = 1 ] && [ -n "${SLURM_JOB_ID:-}" ]; then
      log "requeueing job $SLURM_JOB_ID; it resumes from the checkpoint"
      scontrol requeue "$SLURM_JOB_ID" || log "scontrol requeue failed: resubmit the job"
    else
      log "to finish: resubmit with the same job name and scene (it resumes)"
    fi
    ;;
  *) log "fastrt-mpi failed with exit code $rc after $seconds s" ;;
esac
exit "$rc"
