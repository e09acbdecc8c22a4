#!/usr/bin/env bash
# A real single-node Slurm cluster (Debian's slurm-wlm: slurmctld + slurmd, with munge for
# authentication), private to one directory: its own config, key, sockets, state, logs and
# ports, so it needs no system configuration and leaves none. For running `star eval` sweeps
# through Slurm on one machine (scripts/slurm-sweep.sh) and for the test that does.
#
#   scripts/slurm-cluster.sh start DIR     # prints `export SLURM_CONF=DIR/slurm.conf`
#   scripts/slurm-cluster.sh stop DIR
#
# Needs slurm-wlm and munge (scripts/bootstrap.sh slurm) and root (slurmd starts jobs as
# their user). On a real cluster none of this is needed: point SLURM_CONF at its config.
set -euo pipefail
cmd="${1:?start|stop}"
DIR="$(mkdir -p "${2:?directory}" && cd "$2" && pwd)"

stop() {
    for pidfile in "$DIR"/slurmd.pid "$DIR"/slurmctld.pid "$DIR"/munged.pid; do
        [ -f "$pidfile" ] || continue
        kill "$(cat "$pidfile")" 2>/dev/null || true
        rm -f "$pidfile"
    done
}

free_port() {
    python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'
}

case "$cmd" in
    stop) stop; exit 0 ;;
    start) ;;
    *) echo "usage: $0 start|stop DIR" >&2; exit 64 ;;
esac

for tool in slurmctld slurmd munged sbatch; do
    command -v "$tool" > /dev/null || { echo "$tool not found: scripts/bootstrap.sh slurm installs slurm-wlm and munge" >&2; exit 1; }
done
[ "$(id -u)" -eq 0 ] || { echo "slurm-cluster.sh: slurmd must run as root" >&2; exit 1; }
stop
mkdir -p "$DIR/state" "$DIR/spool" "$DIR/munge"
chmod 700 "$DIR/munge"
# munged insists on a private key and directories nobody else can write.
[ -f "$DIR/munge/munge.key" ] || { dd if=/dev/urandom of="$DIR/munge/munge.key" bs=1024 count=1 status=none; chmod 400 "$DIR/munge/munge.key"; }
munged --force --socket="$DIR/munge/munge.socket" --key-file="$DIR/munge/munge.key" \
    --pid-file="$DIR/munged.pid" --log-file="$DIR/munged.log" --seed-file="$DIR/munge/munge.seed"

host="$(hostname -s)"
cpus="$(nproc)"
# Memory Slurm may hand out: what the machine has, less a tenth for the system.
mem_mb="$(awk '/MemTotal/ { printf "%d", $2 / 1024 * 0.9 }' /proc/meminfo)"
ctld_port="$(free_port)"
slurmd_port="$(free_port)"
cat > "$DIR/slurm.conf" <<EOF
# Written by scripts/slurm-cluster.sh: a single-node cluster private to this directory.
ClusterName=star
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
AuthType=auth/munge
AuthInfo=socket=$DIR/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$DIR/state
SlurmdSpoolDir=$DIR/spool
SlurmctldPidFile=$DIR/slurmctld.pid
SlurmdPidFile=$DIR/slurmd.pid
SlurmctldLogFile=$DIR/slurmctld.log
SlurmdLogFile=$DIR/slurmd.log
# No cgroups: a container or VM need not grant them.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
ReturnToService=2
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem_mb State=UNKNOWN
PartitionName=star Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF="$DIR/slurm.conf"
slurmctld -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF"
# Ready when the node is idle (slurmd registered with slurmctld).
for _ in $(seq 1 100); do
    state="$(sinfo -h -N -o '%T' 2>/dev/null | head -n1 || true)"
    if [ "$state" = idle ]; then
        echo "export SLURM_CONF=$SLURM_CONF"
        exit 0
    fi
    sleep 0.2
done
echo "slurm-cluster.sh: the node did not become idle (state '${state:-none}'); logs in $DIR:" >&2
tail -5 "$DIR/slurmctld.log" "$DIR/slurmd.log" >&2 || true
stop
exit 1
