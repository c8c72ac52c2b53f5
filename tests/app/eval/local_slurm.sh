#!/usr/bin/env bash
# A real single-node Slurm (munged, slurmctld, slurmd) in a temporary folder, as root and
# without systemd (recipe: shared/notes/slurm-single-node.md). Nothing touches /etc.
#   local_slurm.sh start DIR   starts the daemons, waits for the node to be idle, and writes
#                              DIR/env (export SLURM_CONF=...) for the caller to source
#   local_slurm.sh stop DIR    stops them by the pids they wrote
# Exits non-zero with a message when the daemons cannot start: a test never passes silently.
set -euo pipefail
export PATH="$PATH:/usr/sbin:/sbin"  # the daemons live in sbin, which a CI environment may leave out
action=${1:?start or stop}
T=${2:?folder}

# A port nothing listens on (a failed connection means free), from a per-process offset.
free_port() {
  local port
  for offset in $(seq 0 400); do
    port=$(( 20000 + ($$ * 7 + offset * 13 + $1) % 20000 ))
    if ! (exec 3<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null; then echo "$port"; return 0; fi
  done
  echo "no free port found" >&2
  return 1
}

stop() {
  for pid_file in "$T/run/slurmd.pid" "$T/run/slurmctld.pid" "$T/munge/pid"; do
    [ -f "$pid_file" ] && kill "$(cat "$pid_file")" 2>/dev/null || true
  done
  # Wait (bounded) for them to go, so the folder can be removed.
  for _ in $(seq 1 50); do
    alive=0
    for pid_file in "$T/run/slurmd.pid" "$T/run/slurmctld.pid" "$T/munge/pid"; do
      [ -f "$pid_file" ] && kill -0 "$(cat "$pid_file")" 2>/dev/null && alive=1
    done
    [ $alive -eq 0 ] && return 0
    sleep 0.2
  done
}

fail() {
  echo "local Slurm: $1" >&2
  for log in "$T/munge/log" "$T/log/slurmctld.log" "$T/log/slurmd.log"; do
    [ -f "$log" ] && { echo "--- $log" >&2; tail -n 20 "$log" >&2; }
  done
  stop
  exit 1
}

if [ "$action" = stop ]; then stop; exit 0; fi
[ "$action" = start ] || { echo "usage: $0 start|stop DIR" >&2; exit 2; }
for tool in munged slurmctld slurmd sbatch sinfo; do
  command -v "$tool" >/dev/null || fail "$tool is not installed (scripts/setup.sh installs slurm-wlm and munge)"
done
mkdir -p "$T"/{state,spool,log,munge,run}
head -c 1024 /dev/urandom > "$T/munge/munge.key"
chmod 400 "$T/munge/munge.key"
munged --key-file="$T/munge/munge.key" --socket="$T/munge/sock" --pid-file="$T/munge/pid" \
       --log-file="$T/munge/log" --seed-file="$T/munge/seed" -f || fail "munged did not start"
HOST=$(hostname -s)
ctld_port=$(free_port 0) || fail "no free port"
slurmd_port=$(free_port 1) || fail "no free port"
[ "$ctld_port" != "$slurmd_port" ] || slurmd_port=$((slurmd_port + 1))
cat > "$T/slurm.conf" <<CONF
ClusterName=avtci
SlurmctldHost=$HOST
AuthType=auth/munge
AuthInfo=socket=$T/munge/sock
CryptoType=crypto/munge
SlurmUser=root
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/run/slurmctld.pid
SlurmdPidFile=$T/run/slurmd.pid
SlurmctldLogFile=$T/log/slurmctld.log
SlurmdLogFile=$T/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
NodeName=$HOST CPUs=$(nproc) RealMemory=$(( $(awk '/MemTotal/ {print $2}' /proc/meminfo) / 1024 - 512 )) State=UNKNOWN
PartitionName=ci Nodes=$HOST Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$T/slurm.conf"
slurmctld -f "$SLURM_CONF" || fail "slurmctld did not start"
slurmd -f "$SLURM_CONF" || fail "slurmd did not start"
# The node turns idle within seconds; give it 30.
for _ in $(seq 1 60); do
  state=$(sinfo -h -N -o '%t' 2>/dev/null | head -n 1 || true)
  [ "$state" = idle ] && { echo "export SLURM_CONF=$SLURM_CONF" > "$T/env"; echo "local Slurm up: node $HOST idle, ports $ctld_port/$slurmd_port"; exit 0; }
  sleep 0.5
done
fail "the node did not become idle (state: ${state:-none})"
