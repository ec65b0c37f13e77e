# A private one-node Slurm cluster (Debian's slurm-wlm) for the tests of
# tools/slurm_batch.sh: slurmctld and slurmd of this machine, with their own
# configuration, state and ports in a scratch folder, found by every Slurm
# command through SLURM_CONF. No munge: auth/none, as only this machine's
# own processes talk to it. The node has 2 CPUs whatever the machine has, so
# that the tests know how many jobs run at once. Sourced; needs root (slurmd
# starts jobs as their user).
#
#   one_node_slurm_start DIR   starts it and waits until the node takes jobs
#   one_node_slurm_stop        stops both daemons (by their process ids)

one_node_slurm_start() {
  local dir=$1 host port i
  host=$(hostname -s)
  mkdir -p "$dir/state" "$dir/spool"
  # Two free ports next to each other, away from Slurm's defaults (6817, 6818).
  for ((i = 0; i < 50; ++i)); do
    port=$((20000 + RANDOM % 20000))
    if ! grep -qiE ":($(printf '%04X' "$port")|$(printf '%04X' $((port + 1)))) " /proc/net/tcp /proc/net/tcp6; then break; fi
  done
  cat > "$dir/slurm.conf" << EOF
ClusterName=hyparktest
SlurmctldHost=$host
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/none
CredType=cred/none
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SlurmctldTimeout=30
SlurmdTimeout=30
NodeName=$host CPUs=2 State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
  export SLURM_CONF="$dir/slurm.conf"
  slurmctld -D -i > "$dir/slurmctld.out" 2>&1 &
  ONE_NODE_SLURMCTLD=$!
  slurmd -D > "$dir/slurmd.out" 2>&1 &
  ONE_NODE_SLURMD=$!
  for ((i = 0; i < 200; ++i)); do  # a minute, on a loaded machine
    if sinfo --noheader --format=%t 2> /dev/null | grep -Eq '^(idle|mix|alloc)'; then return 0; fi
    sleep 0.3
  done
  echo "one_node_slurm: the node did not come up; slurmctld log:" >&2
  tail -20 "$dir/slurmctld.log" "$dir/slurmd.log" >&2 || true
  return 1
}

one_node_slurm_stop() {
  [[ -n "${ONE_NODE_SLURMD:-}" ]] && kill "$ONE_NODE_SLURMD" 2> /dev/null && wait "$ONE_NODE_SLURMD" 2> /dev/null
  [[ -n "${ONE_NODE_SLURMCTLD:-}" ]] && kill "$ONE_NODE_SLURMCTLD" 2> /dev/null && wait "$ONE_NODE_SLURMCTLD" 2> /dev/null
  ONE_NODE_SLURMD=""
  ONE_NODE_SLURMCTLD=""
  return 0
}
