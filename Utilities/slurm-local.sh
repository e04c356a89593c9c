#!/usr/bin/env bash
# A single-node SLURM cluster on this machine, for testing the Snakemake workflow's
# SLURM path (Debian 12's slurm-wlm 22.05 and munge; needs root).
#   bash Utilities/slurm-local.sh start   write a configuration, start munged, slurmctld, slurmd
#   bash Utilities/slurm-local.sh stop    stop them
#   bash Utilities/slurm-local.sh env     print the export line clients need (SLURM_CONF)
# Everything lives in ${DSCSEG_SLURM_DIR:-/tmp/dscseg-slurm}; nothing outside it changes
# but munge's run directory (a munged that was running already is left alone). Job completions are logged to jobs.txt there (the
# cluster's accounting, without a database).
set -euo pipefail

DIR="${DSCSEG_SLURM_DIR:-/tmp/dscseg-slurm}"
CONF="${DIR}/slurm.conf"
HOST="$(hostname -s)"

log() { echo "slurm-local.sh: $*"; }

start() {
  [ "$(id -u)" -eq 0 ] || { echo "slurm-local.sh: error: needs root" >&2; exit 1; }
  command -v slurmctld >/dev/null && command -v munged >/dev/null ||
    { echo "slurm-local.sh: error: install slurm-wlm and munge first" >&2; exit 1; }
  # Another controller on this host would take the jobs (and the ports): refuse.
  if pgrep -x slurmctld >/dev/null || pgrep -x slurmd >/dev/null; then
    echo "slurm-local.sh: error: a slurmctld or slurmd runs on this machine already" >&2
    exit 1
  fi
  mkdir -p "${DIR}/state" "${DIR}/spool" "${DIR}/log"
  local cpus mem
  cpus="$(nproc)"
  mem="$(awk '/MemTotal/ {print int($2 / 1024 * 0.9)}' /proc/meminfo)"
  cat > "${CONF}" <<CONF
ClusterName=dscseg
SlurmctldHost=${HOST}
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
StateSaveLocation=${DIR}/state
SlurmdSpoolDir=${DIR}/spool
SlurmctldPidFile=${DIR}/slurmctld.pid
SlurmdPidFile=${DIR}/slurmd.pid
SlurmctldLogFile=${DIR}/log/slurmctld.log
SlurmdLogFile=${DIR}/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
MpiDefault=none
ReturnToService=2
JobCompType=jobcomp/filetxt
JobCompLoc=${DIR}/jobs.txt
JobAcctGatherType=jobacct_gather/linux
NodeName=${HOST} CPUs=${cpus} RealMemory=${mem} State=UNKNOWN
PartitionName=debug Nodes=${HOST} Default=YES MaxTime=INFINITE State=UP
CONF
  mkdir -p /run/munge
  chown munge:munge /run/munge 2>/dev/null || true
  if ! pgrep -x munged >/dev/null; then
    su -s /bin/sh munge -c "munged" 2>/dev/null || munged --force
    cat /run/munge/munged.pid > "${DIR}/munged.pid" 2>/dev/null || true  # ours: stop stops it
  fi
  for _ in $(seq 1 20); do
    [ -S /run/munge/munge.socket.2 ] && break
    sleep 0.5
  done
  [ -S /run/munge/munge.socket.2 ] || { echo "slurm-local.sh: error: munged did not start" >&2; exit 1; }
  SLURM_CONF="${CONF}" slurmctld -f "${CONF}"
  SLURM_CONF="${CONF}" slurmd -f "${CONF}"
  for _ in $(seq 1 30); do
    if SLURM_CONF="${CONF}" sinfo -h -o %t 2>/dev/null | grep -q -E '^(idle|mix|alloc)'; then
      log "cluster up: node ${HOST}, ${cpus} CPUs, ${mem} MB; export SLURM_CONF=${CONF}"
      return
    fi
    sleep 1
  done
  echo "slurm-local.sh: error: the node did not come up (see ${DIR}/log)" >&2
  exit 1
}

stop() {
  [ -f "${CONF}" ] || { log "not running"; return; }
  SLURM_CONF="${CONF}" scontrol shutdown 2>/dev/null || true
  for f in slurmd slurmctld munged; do
    [ -f "${DIR}/${f}.pid" ] && kill "$(cat "${DIR}/${f}.pid")" 2>/dev/null || true
  done
  log "stopped"
}

case "${1:-}" in
  start) start ;;
  stop) stop ;;
  env) echo "export SLURM_CONF=${CONF}" ;;
  *) echo "usage: $0 start|stop|env" >&2; exit 2 ;;
esac
