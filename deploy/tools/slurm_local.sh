#!/usr/bin/env bash
# A private single-node Slurm cluster (Debian's slurm-wlm 22.05 + munge) that lives entirely in
# one folder, for the tests of `fourlegs sweep --engine slurm`. Runs as root, needs no systemd,
# and touches nothing outside DIR: its own munged (own socket, key, pid, log and seed files), its
# own slurm.conf, state, spool, pid and log files. The system's /etc/slurm and /etc/munge (if
# any) are neither read nor changed, so it does not clash with a real cluster or munged.
#
# usage:
#   slurm_local.sh available          exit 0 if the binaries are installed and we are root;
#                                     else say why not and exit 1 (tests skip on that)
#   slurm_local.sh install            apt-get the Debian packages if any is missing
#   slurm_local.sh start DIR [CPUS]   start munged, slurmctld and slurmd in DIR (absolute; created);
#                                     the node has CPUS CPUs (default: nproc). Prints
#                                     `SLURM_CONF=DIR/slurm.conf` on success: clients (sbatch,
#                                     squeue, scontrol, ...) need only that in their environment,
#                                     as slurm.conf's AuthInfo names the private munge socket.
#   slurm_local.sh stop DIR           cancel the jobs, stop the daemons, kill what is left of the
#                                     jobs, remove the sockets. Safe to repeat or after a failed start.
#
# Environment: SLURM_LOCAL_MIN_JOB_AGE, slurm.conf's MinJobAge (2 to 65533; 22.05 turns 0, the
# documented "keep forever", into 2): seconds a finished job stays visible in squeue -t all and
# scontrol show job (no accounting here remembers it after; then both say "Invalid job id
# specified" and exit 1). It also sets how often `sbatch --wait` polls: 2 s, then x4 while below
# MinJobAge/2, up to 32 s. Default 17: finished jobs stay visible ~17-35 s, --wait polls every
# 8 s. Slurm's default 300 keeps them 5 minutes, but --wait then polls every 32 s (a 15 s job
# returns after 42 s); 5 or less polls every 2 s but forgets jobs within ~5-30 s.
# Progress and errors go to stderr; stdout carries only the SLURM_CONF line.
set -euo pipefail

readonly packages=(slurmctld slurmd slurm-client munge)
readonly daemons=(munged slurmctld slurmd slurmstepd)
readonly clients=(munge sbatch squeue scontrol sinfo scancel)
readonly node_name=localnode
readonly partition=local
# Marks DIR as ours: start only clears, and stop only acts on, a folder that has it.
readonly marker=.slurm_local
# Unix socket paths are limited to 108 bytes; slurmd puts one per job step in its spool
# (DIR/spool/localnode_JOBID.STEPID), so DIR must stay well under that.
readonly max_dir_length=60
readonly start_timeout=30 # seconds for the whole start, up to an idle node
readonly stop_timeout=10  # seconds a daemon gets after SIGTERM before SIGKILL

say() { echo "slurm_local: $*" >&2; }

usage() {
  sed -n '/^# usage:/,/^# Environment/p' "${BASH_SOURCE[0]}" | sed '$d; s/^# \{0,1\}//' >&2
  exit 2
}

# --- processes --------------------------------------------------------------------------------

# True while PID runs. A zombie counts as gone: kill -0 still succeeds on one, and in this VM
# init may take a moment to reap a daemon that has exited.
pid_alive() {
  local state
  [ -r "/proc/$1/stat" ] || return 1
  state="$(sed 's/^.*) //' "/proc/$1/stat" 2>/dev/null | cut -d' ' -f1)" || return 1
  [ -n "$state" ] && [ "$state" != Z ]
}

# True if PID runs the program $2 (a full path), so a stale pid file whose pid was reused by
# another program never gets it killed. /usr/sbin/slurm* are alternatives symlinks to *-wlm,
# and /proc/PID/exe names the real file.
pid_runs() {
  pid_alive "$1" && [ "$(readlink "/proc/$1/exe" 2>/dev/null)" = "$(readlink -f "$2")" ]
}

# The pid in pid file $1 if that process runs program $2; else nothing (and status 1).
pid_from_file() {
  local pid
  [ -r "$1" ] || return 1
  pid="$(tr -dc 0-9 <"$1")"
  [ -n "$pid" ] && pid_runs "$pid" "$2" || return 1
  echo "$pid"
}

# SIGTERM the pids given, wait up to stop_timeout seconds, then SIGKILL the survivors and wait a
# little more. Returns 1 if any survives even that.
terminate() {
  local pid deadline left=()
  [ $# -gt 0 ] || return 0
  kill -TERM "$@" 2>/dev/null || true
  deadline=$((SECONDS + stop_timeout))
  while :; do
    left=()
    for pid in "$@"; do pid_alive "$pid" && left+=("$pid"); done
    [ ${#left[@]} -gt 0 ] || return 0
    [ $SECONDS -lt $deadline ] || break
    sleep 0.2
  done
  say "still running after SIGTERM, sending SIGKILL: ${left[*]}"
  kill -KILL "${left[@]}" 2>/dev/null || true
  for _ in $(seq 25); do
    left=()
    for pid in "$@"; do pid_alive "$pid" && left+=("$pid"); done
    [ ${#left[@]} -gt 0 ] || return 0
    sleep 0.2
  done
  say "could not kill: ${left[*]}"
  return 1
}

# Stops the daemon whose pid file is $2 and whose binary is $3; $1 names it in messages.
stop_daemon() {
  local pid
  if pid="$(pid_from_file "$2" "$3")"; then
    say "stopping $1 (pid $pid)"
    terminate "$pid" || return 1
  fi
  rm -f "$2"
}

# The pids of this cluster's job processes: every slurmstepd started by our slurmd, and every
# process of a job submitted to it. Both carry SLURM_CONF=$1 in their environment (slurmd is
# started with it and slurmstepd inherits slurmd's environment; jobs get the submitter's, which
# must have it to reach our slurmctld); job processes also carry SLURM_JOB_ID. A process that
# merely has our SLURM_CONF (the test calling this script, this script itself) is left alone.
job_pids() {
  local env_file pid stepd
  stepd="$(readlink -f /usr/sbin/slurmstepd)"
  # One grep over every environment (NUL-separated entries) finds the few candidates quickly.
  { grep -lzxF "SLURM_CONF=$1" /proc/[0-9]*/environ 2>/dev/null || true; } | while read -r env_file; do
    pid="${env_file#/proc/}"
    pid="${pid%/environ}"
    if [ "$pid" = $$ ] || [ "$pid" = "$BASHPID" ] || ! pid_alive "$pid"; then continue; fi
    if grep -qz '^SLURM_JOB_ID=' "$env_file" 2>/dev/null ||
      [ "$(readlink "/proc/$pid/exe" 2>/dev/null)" = "$stepd" ]; then
      echo "$pid"
    fi
  done
}

# --- checks -----------------------------------------------------------------------------------

# Why this machine cannot run the cluster, one reason a line; nothing if it can.
unavailable_reasons() {
  local name missing
  [ "$(id -u)" -eq 0 ] || echo "not root (slurmd must run as root to start jobs)"
  for name in "${daemons[@]}"; do
    [ -x "/usr/sbin/$name" ] || echo "/usr/sbin/$name is missing"
  done
  for name in "${clients[@]}"; do
    command -v "$name" >/dev/null || echo "$name is not on PATH"
  done
  missing="$(missing_packages)"
  [ -z "$missing" ] || echo "packages not installed: $missing (slurm_local.sh install)"
}

# The packages of $packages that dpkg does not have installed, space-separated.
missing_packages() {
  local package missing=()
  for package in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" ||
      missing+=("$package")
  done
  echo "${missing[*]}"
}

cmd_available() {
  local reasons
  reasons="$(unavailable_reasons)"
  if [ -n "$reasons" ]; then
    say "a local slurm cluster cannot run here:"
    echo "  ${reasons//$'\n'/$'\n  '}" >&2
    return 1
  fi
  return 0
}

# slurm-wlm is only a meta-package that would also pull ~28 plugin and -dev packages (hdf5,
# influxdb, rocm, ...); these four are all the cluster needs. policy-rc.d or the lack of systemd
# keeps the packages' own services from starting; they would use /etc and are never used here.
cmd_install() {
  local missing
  missing="$(missing_packages)"
  if [ -z "$missing" ]; then
    say "every package is installed: ${packages[*]}"
    return 0
  fi
  [ "$(id -u)" -eq 0 ] || { say "need root to install: $missing"; return 1; }
  say "installing: $missing"
  # shellcheck disable=SC2086 # one word per package
  DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends $missing
}

# --- start ------------------------------------------------------------------------------------

# A TCP port that nothing on this machine uses now (listening or connected), outside the
# ephemeral range so an outgoing connection is unlikely to take it before the daemon binds it.
# Ports in $* are skipped too.
free_port() {
  local port
  for _ in $(seq 200); do
    port=$((20000 + (RANDOM * 32768 + RANDOM) % 12000))
    [[ " $* " == *" $port "* ]] && continue
    if command -v ss >/dev/null; then
      [ -z "$(ss -Htan "( sport = :$port )" 2>/dev/null)" ] || continue
    elif (exec 3<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null; then
      continue
    fi
    echo "$port"
    return 0
  done
  return 1
}

# On a failed start: say what failed, show the end of the log to read (and of the daemon's
# stderr, DIR/log/NAME.out, where it writes what fails before its log is open, e.g. a bad
# slurm.conf), stop whatever was started, exit 1.
fail_start() {
  local what="$1" logfile="${2:-}" file
  trap - ERR
  say "start FAILED: $what"
  if [ -n "$logfile" ]; then
    for file in "$logfile" "${logfile%.log}.out"; do
      if [ -s "$file" ]; then
        say "read $file; its last lines:"
        tail -n 15 "$file" 2>/dev/null | sed 's/^/  | /' >&2 || true
      fi
    done
    [ -s "$logfile" ] || say "(its log $logfile is empty or missing)"
  fi
  cmd_stop "$dir" >/dev/null 2>&1 || true
  exit 1
}

write_conf() {
  local cpus="$1" ctld_port="$2" slurmd_port="$3" min_job_age="$4" host
  # slurmctld only runs where SlurmctldHost names this host (its short name, or localhost),
  # and resolves the name given in parentheses for its address; 127.0.0.1 keeps it on loopback.
  host="$(hostname -s)"
  cat >"$dir/slurm.conf" <<EOF
# Written by deploy/tools/slurm_local.sh: a private single-node cluster in $dir.
ClusterName=fourlegs-local
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
# slurmctld binds to its SlurmctldHost address, slurmd to its NodeAddr (both 127.0.0.1), not
# to INADDR_ANY (every interface), the default.
CommunicationParameters=NoCtldInAddrAny,NoInAddrAny
SlurmUser=root
SlurmdUser=root

# The private munge: both the auth and the cred plugin take the socket from AuthInfo.
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge/munge.socket

StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/run/slurmctld.pid
SlurmdPidFile=$dir/run/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
# An empty plugin stack, not the system's /etc/slurm/plugstack.conf.
PlugStackConfig=$dir/plugstack.conf
MailProg=/bin/true

# No cgroups (none may be delegated to us, and none are needed), no accounting.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SwitchType=switch/none
MpiDefault=none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU

# Short timeouts: a quick start and stop, and a quick cleanup of a killed job.
SlurmctldTimeout=10
SlurmdTimeout=30
MessageTimeout=5
InactiveLimit=0
KillWait=2
Waittime=0
# How long a finished job stays visible in squeue and scontrol, and so how often sbatch --wait
# polls (see the header).
MinJobAge=$min_job_age
# Start a batch job as soon as it is submitted or a CPU frees (default: up to 3 s later).
SchedulerParameters=batch_sched_delay=0
MaxArraySize=10001
ReturnToService=2
# Trust the CPU count given here even where it differs from the hardware (no "Low CPUs" drain).
SlurmdParameters=config_overrides

NodeName=$node_name NodeAddr=127.0.0.1 NodeHostname=$host CPUs=$cpus State=UNKNOWN
PartitionName=$partition Nodes=$node_name Default=YES MaxTime=INFINITE State=UP
EOF
}

# Waits until "$@" succeeds, at most until the start deadline; fails the start naming $what and
# $logfile if it does not, or at once if the daemon $pidfile/$exe has exited meanwhile.
wait_for() {
  local what="$1" logfile="$2" pidfile="$3" exe="$4"
  shift 4
  while ! "$@" >/dev/null 2>&1; do
    if [ -n "$pidfile" ] && [ -s "$pidfile" ] && ! pid_from_file "$pidfile" "$exe" >/dev/null; then
      fail_start "$what: the daemon exited" "$logfile"
    fi
    [ $SECONDS -lt "$deadline" ] || fail_start "$what: not within ${start_timeout}s" "$logfile"
    sleep 0.2
  done
}

munge_works() { munge -n -S "$dir/munge/munge.socket" | unmunge -S "$dir/munge/munge.socket"; }
ctld_up() { scontrol ping | grep -q 'is UP'; }
node_idle() { [ "$(sinfo -h -n "$node_name" -o %T)" = idle ]; }

cmd_start() {
  dir="${1:-}"
  local cpus="${2:-$(nproc)}" ctld_port slurmd_port started=$SECONDS
  [[ "$dir" == /?* ]] || { say "start: DIR must be an absolute path (not /), not '${dir}'"; exit 2; }
  dir="${dir%/}"
  [ ${#dir} -le $max_dir_length ] ||
    { say "start: DIR is longer than $max_dir_length characters (unix socket paths in it would be too long): $dir"; exit 2; }
  [[ "$cpus" =~ ^[1-9][0-9]*$ ]] || { say "start: CPUS must be a positive integer, not '$cpus'"; exit 2; }
  local min_job_age="${SLURM_LOCAL_MIN_JOB_AGE:-17}"
  if ! [[ "$min_job_age" =~ ^[0-9]{1,5}$ ]] || [ "$min_job_age" -lt 2 ] || [ "$min_job_age" -gt 65533 ]; then
    say "start: SLURM_LOCAL_MIN_JOB_AGE must be 2 to 65533 seconds, not '$min_job_age'"; exit 2;
  fi
  cmd_available || exit 1
  # start clears DIR's state, spool, run, log and munge folders: only in a folder of its own.
  if [ -d "$dir" ] && [ ! -e "$dir/$marker" ] && [ -n "$(ls -A "$dir")" ]; then
    say "start: $dir is neither empty nor a slurm_local.sh folder (no $marker); give it a new or empty folder"
    exit 2
  fi
  local name
  for name in munged slurmctld slurmd; do
    if pid_from_file "$dir/run/$name.pid" "/usr/sbin/$name" >/dev/null ||
      pid_from_file "$dir/munge/$name.pid" "/usr/sbin/$name" >/dev/null; then
      say "start: a cluster already runs in $dir ($name); stop it first"
      exit 1
    fi
  done
  deadline=$((SECONDS + start_timeout))
  trap 'fail_start "unexpected error at line $LINENO of ${BASH_SOURCE[0]}" ""' ERR

  # Clients and daemons alike find the cluster through SLURM_CONF; slurmstepd inherits it from
  # slurmd, which lets stop recognise this cluster's job processes.
  export SLURM_CONF="$dir/slurm.conf"
  # A fresh cluster each time: no job or node state recovered from an earlier run in DIR.
  rm -rf "$dir/state" "$dir/spool" "$dir/run" "$dir/log" "$dir/munge"
  mkdir -p "$dir"
  : >"$dir/$marker"
  chmod go-w "$dir"
  mkdir -m 0755 "$dir/munge" "$dir/state" "$dir/spool" "$dir/run" "$dir/log"
  : >"$dir/plugstack.conf"

  # munged refuses a key that others may read, and a key, socket or log folder that others may
  # write to without the sticky bit: DIR (made so above) and every folder above it.
  if command -v mungekey >/dev/null; then
    mungekey --create --bits=1024 --keyfile="$dir/munge/munge.key" 2>/dev/null ||
      fail_start "mungekey could not write $dir/munge/munge.key"
  else
    dd if=/dev/urandom of="$dir/munge/munge.key" bs=128 count=1 status=none
  fi
  chmod 0400 "$dir/munge/munge.key"
  say "starting munged"
  /usr/sbin/munged --socket="$dir/munge/munge.socket" --key-file="$dir/munge/munge.key" \
    --pid-file="$dir/munge/munged.pid" --log-file="$dir/munge/munged.log" \
    --seed-file="$dir/munge/munged.seed" --origin=127.0.0.1 \
    </dev/null >>"$dir/munge/munged.log" 2>&1 ||
    fail_start "munged did not start" "$dir/munge/munged.log"
  wait_for "munged (a credential through $dir/munge/munge.socket)" "$dir/munge/munged.log" \
    "$dir/munge/munged.pid" /usr/sbin/munged munge_works

  ctld_port="$(free_port)" || fail_start "no free TCP port found for slurmctld"
  slurmd_port="$(free_port "$ctld_port")" || fail_start "no free TCP port found for slurmd"
  write_conf "$cpus" "$ctld_port" "$slurmd_port" "$min_job_age"

  # Both daemonise (fork, setsid, stdio to /dev/null) and write their pid files; nothing of
  # theirs holds the caller's stdout open, so a caller reading it through a pipe is not blocked.
  say "starting slurmctld on 127.0.0.1:$ctld_port"
  /usr/sbin/slurmctld -f "$SLURM_CONF" </dev/null >>"$dir/log/slurmctld.out" 2>&1 ||
    fail_start "slurmctld did not start" "$dir/log/slurmctld.log"
  wait_for "slurmctld (scontrol ping)" "$dir/log/slurmctld.log" \
    "$dir/run/slurmctld.pid" /usr/sbin/slurmctld ctld_up

  say "starting slurmd on 127.0.0.1:$slurmd_port"
  /usr/sbin/slurmd -f "$SLURM_CONF" -N "$node_name" </dev/null >>"$dir/log/slurmd.out" 2>&1 ||
    fail_start "slurmd did not start" "$dir/log/slurmd.log"
  wait_for "node $node_name idle in sinfo" "$dir/log/slurmd.log" \
    "$dir/run/slurmd.pid" /usr/sbin/slurmd node_idle

  trap - ERR
  say "cluster up in $((SECONDS - started))s: node $node_name, $cpus CPUs, partition $partition"
  echo "SLURM_CONF=$SLURM_CONF"
}

# --- stop -------------------------------------------------------------------------------------

cmd_stop() {
  local dir="${1:-}" status=0 jobs pids
  [[ "$dir" == /* ]] || { say "stop: DIR must be an absolute path, not '${dir}'"; exit 2; }
  dir="${dir%/}"
  if [ ! -e "$dir/$marker" ]; then
    say "stop: $dir is not a slurm_local.sh folder (no $marker); nothing to stop"
    return 0
  fi
  export SLURM_CONF="$dir/slurm.conf"

  # Cancel the jobs while slurmctld and slurmd still run, so the steps end the normal way.
  if pid_from_file "$dir/run/slurmctld.pid" /usr/sbin/slurmctld >/dev/null; then
    jobs="$(timeout 10 squeue -h -o %A 2>/dev/null | sort -u | tr '\n' ' ')" || jobs=""
    if [ -n "${jobs// /}" ]; then
      say "cancelling jobs: $jobs"
      # shellcheck disable=SC2086 # one word per job id
      timeout 10 scancel $jobs 2>/dev/null || true
      # Until slurm has ended them (not until every process is gone: one that left the job's
      # process tree is not slurm's to end, and is killed below).
      for _ in $(seq 50); do
        [ -n "$(timeout 5 squeue -h -o %A -t RUNNING,COMPLETING,CONFIGURING,SUSPENDED 2>/dev/null)" ] || break
        sleep 0.2
      done
    fi
  fi

  stop_daemon slurmd "$dir/run/slurmd.pid" /usr/sbin/slurmd || status=1
  stop_daemon slurmctld "$dir/run/slurmctld.pid" /usr/sbin/slurmctld || status=1

  # Whatever survived of the jobs (a step slurmd could not end, a process a job left behind).
  pids="$(job_pids "$SLURM_CONF" | tr '\n' ' ')"
  if [ -n "${pids// /}" ]; then
    say "killing job processes left behind: $pids"
    # shellcheck disable=SC2086 # one word per pid
    terminate $pids || status=1
  fi

  # munged last: slurmd and slurmctld talk to it until they exit.
  stop_daemon munged "$dir/munge/munged.pid" /usr/sbin/munged || status=1

  # The unix sockets: munged's (it leaves its lock file), and slurmd's per-step ones.
  rm -f "$dir/munge/munge.socket" "$dir/munge/munge.socket.lock"
  [ ! -d "$dir/spool" ] || find "$dir/spool" -type s -delete 2>/dev/null || true
  if [ $status -eq 0 ]; then say "stopped the cluster in $dir"; else say "stop: something survived (see above)"; fi
  return $status
}

# --- main -------------------------------------------------------------------------------------

dir=""
deadline=0
case "${1:-}" in
  available) [ $# -eq 1 ] || usage; cmd_available ;;
  install) [ $# -eq 1 ] || usage; cmd_install ;;
  start) if [ $# -lt 2 ] || [ $# -gt 3 ]; then usage; fi; cmd_start "$2" "${3:-}" ;;
  stop) [ $# -eq 2 ] || usage; cmd_stop "$2" ;;
  *) usage ;;
esac
