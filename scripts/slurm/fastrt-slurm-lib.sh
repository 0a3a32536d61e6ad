# fastrt-slurm-lib.sh: the functions fastrt.sbatch, fastrt-frames.sbatch and fastrt-movie.sbatch
# share (sourced, not run). Each script defines before it sources this file:
#   prog    its name, for the log lines          where   a prefix for its lines ("" or "entry 3: ")
#   unit    "job" or "task", in the messages     log     its log function
# and after it, a resubmit_command function and the step's settings (launch, bin, args).
# shellcheck shell=bash disable=SC2154,SC2034,SC2153  # those names belong to the scripts

# Seconds of a SLURM duration ([D-]HH:MM:SS, MM:SS, SS); nothing for UNLIMITED and the like.
slurm_seconds() {
  local t=$1 d=0 h=0 m=0 s=0 parts
  case $t in '' | *[!0-9:-]*) return 1 ;; esac
  if [[ $t == *-* ]]; then d=${t%%-*}; t=${t#*-}; fi
  IFS=: read -r -a parts <<<"$t"
  case ${#parts[@]} in
    3) h=${parts[0]} m=${parts[1]} s=${parts[2]} ;;
    2) m=${parts[0]} s=${parts[1]} ;;
    1) s=${parts[0]} ;;
    *) return 1 ;;
  esac
  echo $((10#$d * 86400 + 10#$h * 3600 + 10#$m * 60 + 10#$s))
}
# "elapsed limit left" of this job in seconds (nothing outside a job or without a limit).
job_seconds() {
  local e l r
  [ -n "${SLURM_JOB_ID:-}" ] || return 1
  read -r e l r < <(squeue -h -j "$SLURM_JOB_ID" -o '%M %l %L' 2>/dev/null) || return 1
  e=$(slurm_seconds "$e") && l=$(slurm_seconds "$l") && r=$(slurm_seconds "$r") || return 1
  echo "$e $l $r"
}
size_of() { stat -c %s "$1" 2>/dev/null || echo 0; }
# A word for a command line: as it is when the shell would keep it, else in single quotes.
shell_word() {
  if [[ $1 =~ ^[A-Za-z0-9_,=/.:+%@-]+$ ]]; then
    printf '%s' "$1"
  elif [[ $1 != *"'"* ]]; then
    printf "'%s'" "$1"
  else
    printf '%q' "$1"
  fi
}
# srun's note "tasks 0-1: Exited with exit code 3" repeats the stop fastrt-mpi has reported; the
# filter drops only that line. It ignores the stop signals, so that scancel, which signals every
# process of the job, cannot cut the ranks' last lines off.
stderr_filter() {
  (trap '' TERM INT USR1 && exec grep --line-buffered -vE \
    '^srun: error: [^ ]+: tasks? [0-9,-]+: Exited with exit code 3$') >&2
}

# Forward the time-limit warning (USR1) and scancel's TERM to the launcher, which passes it to
# every rank; remember which one came. While the script waits for the limit, TERM is the limit.
got_signal=
signals=0
holding=
# shellcheck disable=SC2317  # called by the traps
on_signal() {
  if [ -n "$holding" ]; then
    log "${where}the time limit came at $(date +%T); SLURM records the $unit as TIMEOUT"
    exit 3
  fi
  got_signal=$1
  signals=$((signals + 1))
  log "${where}got SIG$1 at $(date +%T.%3N); asking the ranks to checkpoint and stop"
  [ -n "${step:-}" ] && kill -s "$1" "$step" 2>/dev/null
  # A SIGUSR1 with 10 minutes or less left is taken for the time-limit warning.
  if [ "$1" = USR1 ] && times=$(job_seconds); then
    read -r elapsed limit left <<<"$times"
    if [ "$left" -le 600 ] && [ $((2 * elapsed)) -lt "$limit" ]; then
      log "warning: the time-limit warning came ${elapsed} s into a ${limit} s limit: more than" \
        "half the $unit went to its lead (--signal=B:USR1@N); choose N well under half the limit"
    fi
  fi
}
trap_stop_signals() {
  trap 'on_signal USR1' USR1
  trap 'on_signal TERM' TERM
  trap 'on_signal INT' INT
}

# Runs "${launch[@]}" "$bin" "${args[@]}" with its stderr through stderr_filter; sets rc.
run_step() {
  local seen filter
  exec 8> >(stderr_filter)
  filter=$!
  "${launch[@]}" "$bin" "${args[@]}" 2>&8 8>&- &
  step=$!
  # wait returns early whenever a trapped signal arrives: wait again until the step has ended.
  while :; do
    seen=$signals
    wait "$step"
    rc=$?
    [ "$seen" = "$signals" ] && break
  done
  exec 8>&-
  wait "$filter" 2>/dev/null  # the ranks' last lines come before the script's own
}

# After a stop (exit 3): requeue on the time-limit warning with REQUEUE_ON_TIMEOUT=1 while
# runs make progress ($1: "yes" when this run added to the checkpoints or outputs), else print
# the resubmit command and, on the time-limit warning with TIMEOUT_STATE=1, wait for the
# limit so that SLURM records TIMEOUT. Returns (exit 3) only where the script should end.
after_stop() {
  local progressed=$1 restart=${SLURM_RESTART_COUNT:-0} left
  if [ "$got_signal" = USR1 ] && [ "$REQUEUE_ON_TIMEOUT" = 1 ] && [ -n "${SLURM_JOB_ID:-}" ]; then
    if [ "$restart" -ge "$MAX_REQUEUES" ]; then
      log "${where}not requeued: restart $restart of MAX_REQUEUES=$MAX_REQUEUES"
    elif [ "$progressed" != yes ]; then
      log "${where}not requeued: this run added no tile to the checkpoint (a longer" \
        "--time, or a smaller N in --signal=B:USR1@N, gives a run time to render)"
    else
      # Said first: slurmctld may end this script as soon as the requeue is taken.
      log "${where}requeuing (restart $((restart + 1)) of at most $MAX_REQUEUES); it resumes" \
        "from the checkpoint"
      scontrol requeue "$SLURM_JOB_ID" && exit 3
      log "${where}scontrol requeue failed"
    fi
  fi
  log "${where}to finish, resubmit (it resumes): $(resubmit_command)"
  if [ "$got_signal" = USR1 ] && [ "$TIMEOUT_STATE" = 1 ] && times=$(job_seconds); then
    read -r _ _ left <<<"$times"
    # Only a warning near the limit is the limit's: a USR1 sent by hand ends at once.
    if [ "$left" -le 600 ]; then
      log "${where}waiting ${left} s for the time limit, so that SLURM records TIMEOUT" \
        "(TIMEOUT_STATE=0: end at once)"
      holding=1
      while :; do
        sleep 5 &
        wait $!
      done
    fi
  fi
}

# The launcher's command line (sets launch); exits 2 for a bad LAUNCHER or mpirun as root.
set_launch() {
  local launcher_opts
  read -r -a launcher_opts <<<"$LAUNCHER_OPTS"
  case $LAUNCHER in
    srun)
      # SLURM 22.05's srun no longer takes --cpus-per-task from the job: pass it on. --quiet:
      # srun's own notes about a step that ends on a signal are not errors of the render.
      launch=(srun --quiet --mpi="$SRUN_MPI" --ntasks="$ntasks" --cpus-per-task="$cpus" --kill-on-bad-exit=1)
      ;;
    mpirun)
      # Open MPI's mpirun reads the allocation itself (and starts its daemons through SLURM).
      # --bind-to none: with 2 ranks or fewer per node it would pin each rank to ONE core.
      # Threads per rank still come from SLURM_CPUS_PER_TASK, which mpirun passes on.
      launch=(mpirun -np "$ntasks" --bind-to none)
      if [ "$(id -u)" -eq 0 ] && [ -z "${OMPI_ALLOW_RUN_AS_ROOT:-}" ]; then
        log "mpirun refuses to run as root: submit as another user, or set" \
          "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 (or use LAUNCHER=srun)"
        exit 2
      fi
      ;;
    *) log "LAUNCHER must be srun or mpirun, not $LAUNCHER"; exit 2 ;;
  esac
  launch+=("${launcher_opts[@]}")
}

# FASTRT_BIN's default (fastrt-mpi from PATH, else ./build of the submit folder); sets bin.
set_bin() {
  if [ -z "$FASTRT_BIN" ]; then
    if command -v fastrt-mpi >/dev/null 2>&1; then
      FASTRT_BIN=$(dirname "$(command -v fastrt-mpi)")
    else
      FASTRT_BIN=${SLURM_SUBMIT_DIR:-$PWD}/build
    fi
  fi
  bin=$FASTRT_BIN/fastrt-mpi
  [ -x "$bin" ] || { log "no fastrt-mpi in $FASTRT_BIN (set FASTRT_BIN=/folder/with/fastrt-mpi)"; exit 2; }
}
