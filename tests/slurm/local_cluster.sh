#!/usr/bin/env bash
# A one-node Slurm cluster on localhost, everything in one folder (no /etc, no system services):
#   source tests/slurm/local_cluster.sh
#   cluster_start DIR     munged, slurmctld, slurmd; exports SLURM_CONF; waits for the node
#   cluster_stop DIR      stops the daemons it started, by their pid files
#   cluster_require       exits 77 (skipped) without what it needs, 1 under CI=true
#   cluster_workdir NAME  a scratch folder $work (cd'd into), the cluster stopped and it removed at exit
#   fail MESSAGE          prints it, the tails of the jobs' and daemons' logs, and exits 1
# Needs root (slurmd starts jobs as their user) and Debian's slurmctld, slurmd, slurm-client, munge.

cluster_require() {
  if [[ $(id -u) -ne 0 || ! -x /usr/sbin/slurmctld || ! -x /usr/sbin/slurmd || ! -x /usr/sbin/munged ]] ||
     ! command -v sbatch >/dev/null 2>&1; then
    if [[ "${CI:-}" == "true" ]]; then
      echo "FAIL: the Slurm test needs root and slurmctld, slurmd, slurm-client, munge (scripts/install-deps.sh --test)"
      exit 1
    fi
    echo "SKIP: needs root and Debian's slurmctld, slurmd, slurm-client and munge"
    exit 77
  fi
}

cluster_workdir() {
  work=$(mktemp -d "/tmp/$1.XXXXXX")
  trap 'cluster_stop "$work/cluster"; rm -rf "$work"' EXIT
  cd "$work"
}

fail() {
  echo "FAIL: $*"
  local f
  for f in "$work"/*/logs/slurm-*.out "$work"/cluster/log/*.log; do
    [[ -f $f ]] && { echo "--- $f"; tail -n 20 "$f"; }
  done
  exit 1
}

cluster_free_port() {  # a TCP port nobody listens on, from a range Slurm does not use by default
  local port
  for port in $(seq "$1" $(($1 + 200))); do
    if ! (exec 3<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null; then echo "$port"; return 0; fi
  done
  return 1
}

cluster_start() {
  local dir=$1 cpus
  dir=$(realpath -m "$dir")
  mkdir -p "$dir"/{munge,state,spool,log}
  chmod 700 "$dir/munge"
  cpus=$(nproc)
  /usr/sbin/mungekey --create --keyfile="$dir/munge/munge.key" --force
  chmod 600 "$dir/munge/munge.key"
  # -f: run although the folder is not owned the way munged likes (a test's scratch folder).
  /usr/sbin/munged -f --key-file="$dir/munge/munge.key" --socket="$dir/munge/munge.socket" \
    --pid-file="$dir/munge/munged.pid" --log-file="$dir/munge/munged.log" --seed-file="$dir/munge/munged.seed"
  local ctld_port slurmd_port
  ctld_port=$(cluster_free_port 36817) && slurmd_port=$(cluster_free_port $((ctld_port + 1))) || return 1
  cat >"$dir/slurm.conf" <<CONF
ClusterName=grovetest
SlurmctldHost=localhost
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
AuthType=auth/munge
AuthInfo=socket=$dir/munge/munge.socket
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/builtin
MpiDefault=none
ReturnToService=2
InactiveLimit=0
MinJobAge=300
KillWait=5
Waittime=0
NodeName=grovenode NodeHostname=localhost NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=grovetest Nodes=grovenode Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF=$dir/slurm.conf
  /usr/sbin/slurmctld -i || return 1
  /usr/sbin/slurmd -N grovenode || return 1
  local i
  for i in $(seq 100); do
    sinfo -h -o %t 2>/dev/null | grep -qx idle && return 0
    sleep 0.2
  done
  echo "local_cluster: the node did not come up; see $dir/log/" >&2
  return 1
}

cluster_stop() {
  local dir pid_file pid i
  dir=$(realpath -m "$1")
  for pid_file in "$dir/slurmd.pid" "$dir/slurmctld.pid" "$dir/munge/munged.pid"; do
    [[ -s $pid_file ]] || continue
    pid=$(cat "$pid_file")
    kill "$pid" 2>/dev/null || continue
    for i in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
  done
}
