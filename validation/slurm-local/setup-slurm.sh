#!/bin/bash
# setup-slurm.sh [start|stop|status]: a one-node Slurm (22.05, Debian 12) on this machine, for
# trying foam-coupler/launcher/slurm-example.sh for real (validation/slurm-local/README.md).
# Not part of setup.sh or CI. Run as root; idempotent (a second start changes nothing that is
# already in place and restarts no running daemon).
#   start   install slurm-wlm and munge if missing, write /etc/slurm/slurm.conf for one node
#           (this machine's short hostname, all its CPUs, partition 'local'), start munged,
#           slurmctld and slurmd by hand (no systemd in this container), wait until the node is idle
#   stop    scontrol shutdown (both Slurm daemons), then stop munged: nothing left running
#   status  sinfo and the daemons' pids
# Choices: proctrack/linuxproc and task/none (no cgroups needed inside a container; a job's
# processes are found by parentage, so a process that calls setsid, as idem-run's mpirun does,
# is still the job's and is signalled by scancel and the time limit); select/cons_tres with
# CR_Core; no accounting; KillWait 10 s (SIGTERM at cancel or time limit, SIGKILL 10 s later).
set -euo pipefail
ACTION="${1:-start}"
NODE="$(hostname -s)"
CONF=/etc/slurm/slurm.conf
MARK="# written by iDEM validation/slurm-local/setup-slurm.sh"
say() { echo "[setup-slurm] $*"; }
pid_alive() { [ -s "$1" ] && kill -0 "$(cat "$1")" 2>/dev/null; }

stop_all() {
    if pid_alive /run/slurmctld.pid || pid_alive /run/slurmd.pid; then
        say "scontrol shutdown (slurmctld and slurmd)"
        scontrol shutdown >/dev/null 2>&1 || true
        for _ in $(seq 50); do pid_alive /run/slurmctld.pid || pid_alive /run/slurmd.pid || break; sleep 0.2; done
    fi
    for d in slurmd slurmctld; do  # scontrol shutdown did not reach it (e.g. slurmctld down)
        if pid_alive /run/$d.pid; then say "stopping $d (pid $(cat /run/$d.pid))"; kill "$(cat /run/$d.pid)"; fi
    done
    if pid_alive /run/munge/munged.pid; then
        say "stopping munged (pid $(cat /run/munge/munged.pid))"; kill "$(cat /run/munge/munged.pid)"
    fi
    say "stopped"
}

case "$ACTION" in
    stop) stop_all; exit 0 ;;
    status) for d in /run/munge/munged.pid /run/slurmctld.pid /run/slurmd.pid; do
                echo "$d: $(pid_alive $d && cat $d || echo 'not running')"; done
            sinfo 2>&1 || true; exit 0 ;;
    start) ;;
    *) echo "usage: $0 [start|stop|status]" >&2; exit 2 ;;
esac
[ "$(id -u)" = 0 ] || { echo "setup-slurm.sh: run as root" >&2; exit 2; }

# 1. packages (slurm-wlm brings slurmctld, slurmd, the client commands and munge)
if ! command -v slurmctld >/dev/null || ! command -v slurmd >/dev/null || ! command -v munged >/dev/null; then
    say "apt-get install slurm-wlm munge"
    DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends slurm-wlm munge
fi

# 2. configuration: one node, this machine, as slurmd sees it
CPUS="$(slurmd -C | sed -n 's/.*CPUs=\([0-9]*\).*/\1/p')"
CPUS="${CPUS:-$(nproc)}"
[ -f "$CONF" ] && ! grep -qF "$MARK" "$CONF" && [ "${FORCE:-0}" != 1 ] && {
    echo "setup-slurm.sh: $CONF exists and was not written by this script; FORCE=1 overwrites it" >&2; exit 2; }
NEW="$(cat <<CONFEOF
$MARK
ClusterName=idem-local
SlurmctldHost=$NODE
AuthType=auth/munge
SlurmUser=slurm
SlurmctldPidFile=/run/slurmctld.pid
SlurmdPidFile=/run/slurmd.pid
StateSaveLocation=/var/spool/slurmctld
SlurmdSpoolDir=/var/spool/slurmd
SlurmctldLogFile=/var/log/slurm/slurmctld.log
SlurmdLogFile=/var/log/slurm/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
KillWait=10
InactiveLimit=0
MinJobAge=300
NodeName=$NODE CPUs=$CPUS State=UNKNOWN
PartitionName=local Nodes=$NODE Default=YES MaxTime=INFINITE State=UP
CONFEOF
)"
if [ ! -f "$CONF" ] || [ "$(cat "$CONF")" != "$NEW" ]; then
    say "writing $CONF (node $NODE, CPUs=$CPUS, partition local)"
    printf '%s\n' "$NEW" > "$CONF"
    CHANGED=1
else
    CHANGED=0
fi
install -d -o slurm -g slurm /var/spool/slurmctld /var/log/slurm
install -d /var/spool/slurmd
install -d -o munge -g munge -m 0755 /run/munge

# 3. daemons: munged (as user munge, as its systemd unit does), slurmctld, slurmd
if ! pid_alive /run/munge/munged.pid; then
    [ -s /etc/munge/munge.key ] || { say "creating /etc/munge/munge.key"; mungekey --create --force; chown munge:munge /etc/munge/munge.key; }
    say "starting munged"; runuser -u munge -- /usr/sbin/munged
fi
munge -n | unmunge >/dev/null || { echo "setup-slurm.sh: munge credential check failed" >&2; exit 1; }
if [ "$CHANGED" = 1 ] && pid_alive /run/slurmctld.pid; then
    say "configuration changed: scontrol reconfigure"; scontrol reconfigure || true
fi
if ! pid_alive /run/slurmctld.pid; then say "starting slurmctld"; slurmctld; fi
if ! pid_alive /run/slurmd.pid; then say "starting slurmd"; slurmd; fi

# 4. wait for the node
for _ in $(seq 60); do
    st="$(sinfo -h -n "$NODE" -o %t 2>/dev/null || true)"
    case "$st" in idle|mix|alloc) break ;; esac
    sleep 1
done
sinfo
case "$st" in
    idle|mix|alloc) say "ready: node $NODE is $st (stop the daemons with: $0 stop)" ;;
    *) say "node $NODE is '$st' after 60 s; see /var/log/slurm/slurmctld.log and slurmd.log"; exit 1 ;;
esac
