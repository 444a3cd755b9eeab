#!/usr/bin/env bash
# The smoke campaign through the shipped Slurm profile on a one-node Slurm cluster started here
# (munged, slurmctld, slurmd with a temporary slurm.conf: this machine's cores and memory, ports
# of our own, state under WORKDIR), against the same campaign run locally:
#  - every rule ran as a Slurm job (job completion log: name madem-<rule>, COMPLETED, exit 0:0);
#  - the profile's resources reached sbatch (CPUs = the rule's threads, memory, time limit, the
#    per-rule time of `figure`);
#  - every result (validated tables, packings, indent.h5 and the CSVs, figures' data, report) is
#    bit-identical to the local run (logs and timings aside);
#  - a job that fails on the cluster (here: cancelled while held, as Slurm ends a job past its time
#    limit) is reported with its Slurm id and log, and the rerun does only what is missing.
# The daemons are stopped by their pids on exit, also on failure.
# usage: check_slurm_campaign.sh BUILD_DIR WORKDIR   (as root; installs slurm-wlm and munge if missing)
set -euo pipefail
build=$1 work=$2
repo=$(cd "$(dirname "$0")/../.." && pwd)
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$work" && mkdir -p "$work"
cluster="$work/cluster"
mkdir -p "$cluster"/{state,spool,log}
sock_dir=$(mktemp -d /tmp/madem-munge.XXXXXX)  # a short path: a socket name has ≤ 107 bytes
chmod 700 "$sock_dir"
pids=()
cleanup() {
  for f in "$cluster/slurmd.pid" "$cluster/slurmctld.pid" "$sock_dir/munged.pid"; do
    [ -s "$f" ] && kill "$(cat "$f")" 2>/dev/null || true
  done
  rm -rf "$sock_dir"
}
trap cleanup EXIT

# --- the cluster
dd if=/dev/urandom of="$sock_dir/munge.key" bs=1024 count=1 2>/dev/null
chmod 600 "$sock_dir/munge.key"
munged --force --key-file="$sock_dir/munge.key" --socket="$sock_dir/munge.sock" --pid-file="$sock_dir/munged.pid" \
  --log-file="$cluster/log/munged.log" --seed-file="$sock_dir/seed"
read -r port1 port2 < <(/usr/bin/python3 -c "
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(('127.0.0.1', 0))
print(*[x.getsockname()[1] for x in s])")
node=$(hostname)
cpus=$(getconf _NPROCESSORS_ONLN)  # (nproc would follow OMP_NUM_THREADS)
mem_mb=$(( $(awk '/MemTotal/ {print $2}' /proc/meminfo) / 1024 * 8 / 10 ))
cat > "$cluster/slurm.conf" <<CONF
ClusterName=madem-test
SlurmctldHost=$node
SlurmctldPort=$port1
SlurmdPort=$port2
AuthType=auth/munge
AuthInfo=socket=$sock_dir/munge.sock
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$cluster/state
SlurmdSpoolDir=$cluster/spool
SlurmctldPidFile=$cluster/slurmctld.pid
SlurmdPidFile=$cluster/slurmd.pid
SlurmctldLogFile=$cluster/log/slurmctld.log
SlurmdLogFile=$cluster/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/filetxt
JobCompLoc=$cluster/log/jobcomp.txt
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
ReturnToService=2
MpiDefault=none
NodeName=$node NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem_mb State=UNKNOWN
PartitionName=test Nodes=$node Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$cluster/slurm.conf"
slurmctld -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF"
for i in $(seq 300); do  # until the node is idle (the test waits for the state, no fixed delay)
  [ "$(sinfo -h -o %t 2>/dev/null)" = idle ] && break
  sleep 0.1
done
[ "$(sinfo -h -o %t)" = idle ] || { cat "$cluster/log/slurmctld.log" | tail; fail "the node did not come up"; }
echo "cluster up: $node, $cpus CPUs, $mem_mb MB"

# --- the campaign, locally and through the profile (same folder name and creation time —
# SOURCE_DATE_EPOCH, which the programs honour — so same provenance)
export SOURCE_DATE_EPOCH=$(date +%s)
smk() {  # extra snakemake arguments
  snakemake -s "$repo/pipelines/Snakefile" --configfile "$repo/pipelines/campaigns/smoke.yaml" \
    --config out_dir="$work/run/results" bin_dir="$build" --directory "$work/run" "$@"
}
mkdir -p "$work/run"
smk -j 2 --quiet > "$work/local.log" 2>&1 || { tail -30 "$work/local.log"; fail "local campaign"; }
mv "$work/run/results" "$work/local"
rm -rf "$work/run/.snakemake"
smk --profile "$repo/pipelines/profiles/slurm" --latency-wait 5 > "$work/slurm.log" 2>&1 ||
  { tail -40 "$work/slurm.log"; fail "campaign through Slurm"; }

# every job through Slurm, completed, with the profile's resources
comp="$cluster/log/jobcomp.txt"
[ -s "$comp" ] || fail "no job completion records"
n_jobs=$(wc -l < "$comp")
grep -v "JobState=COMPLETED" "$comp" && fail "a job did not complete"
grep -v "ExitCode=0:0" "$comp" && fail "a job exited non-zero"
[ "$n_jobs" -ge 10 ] || fail "only $n_jobs Slurm jobs"
for rule in validate_table prepare indent figure report; do
  grep -q "Name=madem-$rule " "$comp" || fail "no Slurm job for rule $rule"
done
# sacct (here from the job completion log: no accounting database on a one-node test cluster)
sacct -c -n -P -o JobName,State > "$work/sacct.txt" 2>&1 || { cat "$work/sacct.txt"; fail "sacct"; }
[ "$(grep -c "^madem-[a-z_]*|COMPLETED$" "$work/sacct.txt")" = "$n_jobs" ] || { cat "$work/sacct.txt"; fail "sacct does not list every job as COMPLETED"; }
threads=$(awk '/^threads_per_run:/ {print $2}' "$repo/pipelines/campaigns/smoke.yaml")
grep "Name=madem-indent " "$comp" | grep -v "Tres=cpu=$threads,mem=4000M" && fail "indent jobs without cpu=$threads, mem=4000M"
grep "Name=madem-indent " "$comp" | grep -v "TimeLimit=600 " && fail "indent jobs without the profile's 600 min"
grep "Name=madem-figure " "$comp" | grep -v "TimeLimit=30 " && fail "figure jobs without their per-rule 30 min"
ls "$work/run/results/slurm-logs/"indent-*.out > /dev/null || fail "no per-job logs in results/slurm-logs"

# the same bits as the local run (logs, timings and the Slurm logs aside)
status=0
n_same=0
while IFS= read -r f; do
  rel=${f#"$work/local/"}
  case "$rel" in logs/*|benchmarks/*|slurm-logs/*) continue ;; esac
  if [ "$rel" = report.md ]; then  # its one timing (the sum of the steps' wall times) aside
    same() { cmp -s <(sed -E 's/(wall times .*): [0-9.]+ min/\1: … min/' "$1") <(sed -E 's/(wall times .*): [0-9.]+ min/\1: … min/' "$2"); }
  else
    same() { cmp -s "$1" "$2"; }
  fi
  if same "$f" "$work/run/results/$rel"; then n_same=$((n_same + 1)); else echo "differs: $rel"; status=1; fi
done < <(find "$work/local" -type f | sort)
[ $status -eq 0 ] || fail "results through Slurm differ from the local run"
[ "$n_same" -ge 20 ] || fail "only $n_same files compared"

# a job that fails on the cluster: the profile as shipped, but every job submitted held; the
# test cancels the first indent job while it is held (as Slurm ends a job past its time limit or
# on a failed node) and releases every other one — the state decides, not the timing. Snakemake
# must name the failed job with its Slurm id and log; the rerun does only what is missing.
rm -rf "$work/run/results/indents" "$work/run/results/report.md" "$work/run/results/figures"
cp -r "$repo/pipelines/profiles/slurm" "$work/held_profile"
sed -i 's/sbatch --parsable/sbatch --parsable --hold/' "$work/held_profile/config.yaml"
smk --profile "$work/held_profile" --latency-wait 5 --restart-times 0 > "$work/held.log" 2>&1 &
smk_pid=$!
cancelled=""
while kill -0 $smk_pid 2>/dev/null; do
  while read -r id name; do
    if [ -z "$cancelled" ] && [ "$name" = madem-indent ]; then scancel "$id"; cancelled=$id
    else scontrol release "$id" 2>/dev/null || true; fi
  done < <(squeue -h -t PD -o "%i %j" 2>/dev/null)
  sleep 0.2
done
wait $smk_pid && fail "the campaign succeeded although a job was cancelled"
[ -n "$cancelled" ] || fail "no indent job was seen to cancel"
grep -q "Error executing rule indent on cluster (jobid: [0-9]*, external: $cancelled," "$work/held.log" ||
  { tail -30 "$work/held.log"; fail "the failed job is not named with its Slurm id $cancelled"; }
grep -q "log: .*logs/indent_.*.log (check log file" "$work/held.log" && grep -q "cluster_jobid: $cancelled" "$work/held.log" || fail "the failed job's log or Slurm id is not named"
smk --profile "$repo/pipelines/profiles/slurm" -n > "$work/resume.log" 2>&1
# missing: the cancelled indent and the indents that take their spot from it (needs_spot_of)
n_all=$(ls "$work/local/indents"/*/complete | wc -l)
n_done=$(ls "$work/run/results/indents"/*/complete 2>/dev/null | wc -l)
n_missing=$((n_all - n_done))
[ "$n_missing" -ge 1 ] || fail "no indent is missing after the cancelled job"
grep -Eq "^indent +$n_missing " "$work/resume.log" && grep -Eq "^report +1 " "$work/resume.log" &&
  ! grep -Eq "^(prepare|validate_table) +[0-9]" "$work/resume.log" ||
  { tail -25 "$work/resume.log"; fail "the rerun would not do exactly what is missing"; }
echo "slurm campaign: $n_jobs jobs through Slurm with the profile's resources; $n_same results bit-identical to the local run; a failed job named with its id and log, the rerun does the $n_missing missing indent(s) and what needs them"
