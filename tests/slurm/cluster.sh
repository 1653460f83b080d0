#!/usr/bin/env bash
# A throwaway single-node SLURM cluster on loopback, for tests/test_slurm.py and CI.
#
#   tests/slurm/cluster.sh up     install munge + slurm from Debian if missing, start the daemons
#   tests/slurm/cluster.sh down   stop the daemons by PID, remove the state directory
#   tests/slurm/cluster.sh status print the daemons' PIDs and `sinfo`
#
# No systemd, no cgroups, no accounting daemon: munged, slurmctld and slurmd run in the foreground
# (-F/-D) in the background of this shell, their PIDs recorded under $VPSWIM_SLURM_DIR.
# `up` and `down` are idempotent. Needs root (apt-get, munge user).
set -euo pipefail

STATE="${VPSWIM_SLURM_DIR:-/tmp/vpswim-slurm}"
SLURM_CONF="/etc/slurm/slurm.conf"
PKGS=(munge slurmctld slurmd slurm-client)
DAEMONS=(slurmd slurmctld munged)

log() { echo "cluster.sh: $*" >&2; }

install_packages() {
    local missing=()
    for cmd in munged slurmctld slurmd sbatch; do
        command -v "$cmd" >/dev/null || missing+=("$cmd")
    done
    ((${#missing[@]} == 0)) && return 0
    log "installing ${PKGS[*]} (missing: ${missing[*]})"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq --no-install-recommends "${PKGS[@]}" >/dev/null
}

alive() { # alive NAME: the recorded PID of daemon NAME is running
    local pidfile="$STATE/$1.pid"
    [[ -f "$pidfile" ]] && kill -0 "$(cat "$pidfile")" 2>/dev/null
}

write_conf() {
    local hw
    # `slurmd -C` prints "NodeName=<host> CPUs=... RealMemory=..." then "UpTime=..."; keep the hardware.
    hw=$(slurmd -C | head -n 1 | sed -e 's/^NodeName=[^ ]* //')
    mkdir -p "$STATE"/{spool,ctld} /etc/slurm
    cat >"$STATE/slurm.conf" <<CONF
# written by tests/slurm/cluster.sh: single node on loopback, no accounting, no cgroups
ClusterName=vpswim-test
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=6817
SlurmdPort=6818
AuthType=auth/munge
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$STATE/ctld
SlurmdSpoolDir=$STATE/spool
SlurmctldPidFile=$STATE/slurmctld.pidfile
SlurmdPidFile=$STATE/slurmd.pidfile
SlurmctldLogFile=$STATE/slurmctld.log
SlurmdLogFile=$STATE/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MailProg=/bin/true
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
ReturnToService=2
MinJobAge=3600
SlurmctldTimeout=30
SlurmdTimeout=30
InactiveLimit=0
KillWait=5
Waittime=0
NodeName=localhost NodeAddr=127.0.0.1 $hw State=UNKNOWN
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
    # The client tools (sbatch, squeue) read /etc/slurm/slurm.conf; keep any site file aside.
    if [[ -e "$SLURM_CONF" && ! -L "$SLURM_CONF" && ! -e "$SLURM_CONF.vpswim-orig" ]]; then
        mv "$SLURM_CONF" "$SLURM_CONF.vpswim-orig"
    fi
    ln -sfn "$STATE/slurm.conf" "$SLURM_CONF"
}

start_munge() {
    alive munged && return 0
    if [[ ! -s /etc/munge/munge.key ]]; then # the package's postinst normally creates it
        mungekey --create --keyfile=/etc/munge/munge.key
        chown munge:munge /etc/munge/munge.key
        chmod 0400 /etc/munge/munge.key
    fi
    mkdir -p /run/munge /var/log/munge /var/lib/munge
    chown munge:munge /run/munge /var/log/munge /var/lib/munge
    chmod 0755 /run/munge
    setpriv --reuid munge --regid munge --init-groups munged -F \
        </dev/null >>"$STATE/munged.out" 2>&1 &
    echo $! >"$STATE/munged.pid"
    for _ in $(seq 50); do
        munge -n </dev/null 2>/dev/null | unmunge >/dev/null 2>&1 && return 0
        sleep 0.1
    done
    log "munged did not come up"; exit 1
}

start_daemon() { # start_daemon NAME ARGS...
    local name=$1; shift
    alive "$name" && return 0
    "$name" "$@" </dev/null >>"$STATE/$name.out" 2>&1 &
    echo $! >"$STATE/$name.pid"
}

wait_node_idle() {
    for _ in $(seq 60); do
        if [[ "$(sinfo -h -N -n localhost -o %t 2>/dev/null)" =~ ^(idle|mix|alloc) ]]; then
            return 0
        fi
        sleep 0.5
    done
    log "node did not become idle"; sinfo -N -l >&2 || true; tail -n 20 "$STATE"/*.log >&2 || true
    exit 1
}

up() {
    install_packages
    if ! alive slurmctld; then write_conf; fi
    start_munge
    start_daemon slurmctld -D -f "$SLURM_CONF"
    start_daemon slurmd -D -N localhost -f "$SLURM_CONF"
    wait_node_idle
    for name in "${DAEMONS[@]}"; do # e.g. a port held by a daemon of an earlier cluster
        alive "$name" || { log "$name exited: see $STATE/$name.out"; exit 1; }
    done
    log "up: $(sinfo -h -N -o '%N %t %c CPUs %m MB')"
}

stop_pid() { # stop_pid NAME: SIGTERM the recorded PID, then SIGKILL after 10 s
    local pidfile="$STATE/$1.pid" pid
    [[ -f "$pidfile" ]] || return 0
    pid=$(cat "$pidfile")
    if kill -0 "$pid" 2>/dev/null; then
        kill -TERM "$pid" 2>/dev/null || true
        for _ in $(seq 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
        kill -KILL "$pid" 2>/dev/null || true
    fi
    rm -f "$pidfile"
}

cancel_jobs() { # cancel this cluster's jobs and wait until their processes are gone
    alive slurmctld || return 0
    local ids
    ids=$(squeue -h -o %A 2>/dev/null || true)
    [[ -n "$ids" ]] && scancel $ids 2>/dev/null || true
    for _ in $(seq 100); do
        [[ -z "$(squeue -h -o %A 2>/dev/null)" ]] && ! pgrep -x slurmstepd >/dev/null && return 0
        sleep 0.2
    done
    log "jobs still running after scancel: $(squeue -h -o '%A %T' | tr '\n' ' ')"
}

down() {
    cancel_jobs
    for name in "${DAEMONS[@]}"; do stop_pid "$name"; done
    if [[ -L "$SLURM_CONF" && "$(readlink "$SLURM_CONF")" == "$STATE/slurm.conf" ]]; then
        rm -f "$SLURM_CONF"
        [[ -e "$SLURM_CONF.vpswim-orig" ]] && mv "$SLURM_CONF.vpswim-orig" "$SLURM_CONF"
    fi
    rm -rf "$STATE"
    log "down"
}

status() {
    for name in "${DAEMONS[@]}"; do
        if alive "$name"; then echo "$name $(cat "$STATE/$name.pid")"; else echo "$name stopped"; fi
    done
    sinfo -N 2>/dev/null || true
}

case "${1:-}" in
    up) up ;;
    down) down ;;
    status) status ;;
    *) echo "usage: $0 up|down|status" >&2; exit 2 ;;
esac
