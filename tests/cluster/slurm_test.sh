#!/usr/bin/env bash
# The README's Slurm job array and merge job, taken from its code blocks, on a single-node Slurm
# that this script starts on this machine and stops again.
#   slurm_test.sh SOURCE HYPERDOG SINGLE WORK
# SOURCE: the source tree (its README.md holds the recipe); HYPERDOG: the built binary; SINGLE:
# the output of single_run.sh (the unsharded suite); WORK: a folder this script owns (emptied
# first).
# Exit code 0: the merged JUnit equals the single run's but for times; 77: Slurm cannot run
# here (the daemons' own error lines are printed); 1: anything else.
set -uo pipefail
src=$1 hyperdog=$2 single=$3/out/suite/junit.xml work=$4
readme=$src/README.md
here=$(cd "$(dirname "$0")" && pwd)
# shellcheck source-path=SCRIPTDIR source=lib.sh
. "$here/lib.sh"

for tool in munged mungekey munge unmunge slurmctld slurmd sbatch squeue scontrol sinfo scancel python3; do
  command -v "$tool" >/dev/null || {
    echo "FAIL: $tool not found (Debian slurm-wlm and munge; tools/install-deps.sh installs them)" >&2
    exit 1
  }
done

# A run killed before its cleanup may have left processes behind: end them first.
kill_marked "$work" || { echo "FAIL: processes of an earlier run in $work cannot be killed" >&2; exit 1; }
rm -rf "$work"
slurm=$work/slurm # the cluster's configuration and logs
# Its state, spool (the job steps' sockets), pid files, munge key and socket: under a short
# path, as a socket's path has at most 107 bytes, that every user may traverse (munged refuses
# a socket folder without x for all).
var=$(mktemp -d "${TMPDIR:-/tmp}/hyperdog-slurm.XXXXXX") && chmod 0755 "$var" || exit 1
recipe=$work/recipe # the folder the recipe runs in
mkdir -p "$slurm/log" "$var"/{state,spool,run,munge} || exit 1
mark=$(marker_of "$work")
export SLURM_CONF=$slurm/slurm.conf

stopped=0
# Stops the cluster: cancels the jobs, stops slurmd, slurmctld and munged, kills what is left
# and checks that no process of this test remains.
stop_cluster() {
  [ $stopped -eq 1 ] && return
  stopped=1
  if [ -s "$var/run/slurmctld.pid" ]; then
    scancel --quiet --user="$(id -un)" 2>/dev/null
    for _ in $(seq 1 20); do
      [ -z "$(squeue -h -o %i 2>/dev/null)" ] && break
      sleep 0.5
    done
  fi
  local f pid
  for f in slurmd slurmctld munged; do
    [ -s "$var/run/$f.pid" ] || continue
    pid=$(cat "$var/run/$f.pid")
    kill -TERM "$pid" 2>/dev/null
    for _ in $(seq 1 20); do
      kill -0 "$pid" 2>/dev/null || break
      sleep 0.5
    done
  done
  note "daemons stopped"
  local left
  left=$(marked_pids "$work")
  if [ -n "$left" ]; then
    # shellcheck disable=SC2086
    fail "still running after slurmd, slurmctld and munged were stopped (killed now):
$(describe_pids $left)"
    kill_marked "$work"
  fi
  left=$(marked_pids "$work")
  # shellcheck disable=SC2086
  [ -z "$left" ] || fail "cannot be killed: $(describe_pids $left)"
  stop_watchdog "$work/watchdog.pid"
  rm -rf "$var"
}
finish() {
  stop_cluster
  if [ "$failures" -gt 0 ]; then
    echo "$failures failure(s); the cluster's logs are in $slurm/log" >&2
    exit 1
  fi
  exit "${1:-0}"
}
trap 'note "interrupted by a signal"; finish 1' INT TERM HUP
trap 'stop_cluster' EXIT
start_watchdog "$work" "$work/watchdog.pid" "$var"

# skip WHAT LOG...: Slurm cannot run here; prints why (the logs' error lines) and exits 77.
skip() {
  local what=$1
  shift
  echo "SKIP: $what" >&2
  # Their error lines but those every start prints here (no PMIx library for the MPI plugins,
  # no state files yet).
  local log
  for log in "$@"; do
    [ -s "$log" ] || continue
    echo "--- $log" >&2
    grep -iE "error|fatal|fail" "$log" |
      grep -vE "pmix|MPI: Cannot create context|Could not open .*state file|Trying backup state save file" |
      tail -20 >&2
  done
  stop_cluster
  [ "$failures" -gt 0 ] && exit 1
  exit 77
}

# munge: a generated key, read only by its owner (munged refuses any other).
mungekey --create --keyfile="$var/munge/munge.key" || exit 1
chmod 0400 "$var/munge/munge.key"
env "$mark" munged --key-file="$var/munge/munge.key" --socket="$var/run/munge.socket" \
  --pid-file="$var/run/munged.pid" --log-file="$slurm/log/munged.log" \
  --seed-file="$var/munge/munged.seed" </dev/null >"$slurm/log/munged.out" 2>&1 ||
  skip "munged did not start: $(cat "$slurm/log/munged.out")" "$slurm/log/munged.log"
munge -S "$var/run/munge.socket" -n | unmunge -S "$var/run/munge.socket" >/dev/null 2>"$slurm/log/unmunge.out" ||
  skip "munge cannot encode and decode a credential: $(cat "$slurm/log/unmunge.out")" "$slurm/log/munged.log"

# slurm.conf: this machine as its only node, its hardware as slurmd sees it (sockets, cores,
# threads, memory), free ports, no cgroups (process tracking through /proc, CPU binding by
# affinity), no accounting.
node_hw=$(slurmd -C | head -1)
node=$(sed -E 's/^NodeName=([^ ]+).*/\1/' <<<"$node_hw")
read -r ctld_port slurmd_port < <(python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])')
cat >"$SLURM_CONF" <<EOF
ClusterName=hyperdog-test
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=$(id -un)
SlurmdUser=$(id -un)
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$var/run/munge.socket
StateSaveLocation=$var/state
SlurmdSpoolDir=$var/spool
SlurmctldPidFile=$var/run/slurmctld.pid
SlurmdPidFile=$var/run/slurmd.pid
SlurmctldLogFile=$slurm/log/slurmctld.log
SlurmdLogFile=$slurm/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/affinity
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
SwitchType=switch/none
ReturnToService=2
MailProg=/bin/true
$node_hw NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
note "slurm.conf: $node_hw, ports $ctld_port and $slurmd_port"

# The daemons in the foreground (-D), each in its own session, their pids in pid files.
logs=("$slurm/log/slurmctld.out" "$slurm/log/slurmd.out" "$slurm/log/slurmctld.log" "$slurm/log/slurmd.log")
env "$mark" setsid slurmctld -D -i </dev/null >"$slurm/log/slurmctld.out" 2>&1 &
ctld_pid=$!
env "$mark" setsid slurmd -D -N "$node" </dev/null >"$slurm/log/slurmd.out" 2>&1 &
slurmd_pid=$!
state=
for _ in $(seq 1 60); do
  for daemon in slurmctld:$ctld_pid slurmd:$slurmd_pid; do
    kill -0 "${daemon#*:}" 2>/dev/null && continue
    wait "${daemon#*:}"
    skip "${daemon%%:*} exited at start (exit code $?)" "${logs[@]}"
  done
  state=$(sinfo -h -n "$node" -o %T 2>/dev/null)
  [ "$state" = idle ] && break
  sleep 0.5
done
[ "$state" = idle ] || skip "node $node is '${state:-not reachable}' after 30 s, not idle" "${logs[@]}"
note "Slurm up: node $node idle"

# The recipe, from the README: the batch script as it stands, the submit and merge commands with
# sbatch options for this machine added on the command line (they override the script's
# #SBATCH lines): 4 shards, and a CPU count the node has (4 where it has more than 4 cores).
make_workdir "$recipe" "$hyperdog" "$src" || exit 1
readme_block "$readme" '^#SBATCH --array' >"$recipe/sweep.sbatch" || exit 1
readme_block "$readme" 'sbatch --parsable' >"$work/submit.sh" || exit 1
cores=$(nproc)
cpus=$((cores > 4 ? 4 : (cores > 1 ? cores - 1 : 1)))
overrides="--array=1-4 --cpus-per-task=$cpus"
n=$(grep -c 'sbatch --parsable sweep.sbatch' "$work/submit.sh")
[ "$n" -eq 1 ] || { echo "FAIL: the README's submit block has $n 'sbatch --parsable sweep.sbatch' lines, expected 1" >&2; finish 1; }
sed "s|sbatch --parsable sweep.sbatch|sbatch --parsable $overrides sweep.sbatch|" "$work/submit.sh" >"$recipe/submit.sh"
note "submitting from $recipe with $overrides:"
cat "$recipe/submit.sh" >&2

start=$SECONDS
(cd "$recipe" && env "$mark" bash submit.sh) >"$work/submit.out" 2>&1
rc=$?
cat "$work/submit.out" >&2
[ $rc -eq 0 ] || { echo "FAIL: the submit commands exit with $rc" >&2; finish 1; }
merge_id=$(sed -nE 's/^Submitted batch job ([0-9]+)$/\1/p' "$work/submit.out")
[ -n "$merge_id" ] || { echo "FAIL: no merge job id in the submit output" >&2; finish 1; }

# Wait for every job (the array and the merge after it), 10 minutes at most.
while [ -n "$(squeue -h -o %i)" ]; do
  [ $((SECONDS - start)) -lt 600 ] || {
    squeue >&2
    echo "FAIL: jobs still queued or running after 600 s" >&2
    finish 1
  }
  sleep 1
done
note "jobs done in $((SECONDS - start)) s:"
scontrol show job -o >"$work/jobs.txt"
# field LINE NAME: the value of NAME=... in one line of `scontrol show job -o`.
field() { tr ' ' '\n' <<<"$1" | sed -n "s/^$2=//p" | head -1; }
while read -r line; do
  task=$(field "$line" ArrayTaskId)
  echo "  job $(field "$line" JobId) $(field "$line" JobName) task ${task:--}:" \
    "$(field "$line" JobState), exit code $(field "$line" ExitCode)" >&2
done <"$work/jobs.txt"

# The array: 4 tasks, each a shard that ran to the end (exit code 0, or 1 for a failed
# expectation) with the CPUs Slurm gave it.
tasks=$(grep -c 'ArrayTaskId=' "$work/jobs.txt")
[ "$tasks" -eq 4 ] || fail "the job array has $tasks tasks, expected 4"
for k in 1 2 3 4; do
  line=$(grep -E "ArrayTaskId=$k " "$work/jobs.txt")
  if ! grep -qE '^(COMPLETED|FAILED)$' <<<"$(field "$line" JobState)" ||
    ! grep -qE '^[01]:0$' <<<"$(field "$line" ExitCode)"; then
    fail "shard $k did not run to the end: $(field "$line" JobState) ($(field "$line" Reason)), exit code $(field "$line" ExitCode)"
  fi
  log=$(field "$line" StdOut)
  [ -s "$log" ] || { fail "shard $k: no log ${log:-(none named)}"; continue; }
  grep -qE ", $cpus jobs?, " "$log" || fail "shard $k did not run $cpus job(s) at once (the CPUs Slurm gave it): $(grep -m1 ' job' "$log")"
  [ -s "$recipe/out/shard-$k/suite.json" ] || fail "shard $k: no out/shard-$k/suite.json"
done
merge_line=$(grep -E "^JobId=$merge_id " "$work/jobs.txt")
[ -n "$merge_line" ] || fail "merge job $merge_id not found"
single_rc=$(cat "$3/exit_code" 2>/dev/null)
merge_rc=$(field "$merge_line" ExitCode)
merge_rc=${merge_rc%%:*}
# afterany: the merge started once every shard had ended (ISO times compare as text).
last_end=$(grep 'ArrayTaskId=' "$work/jobs.txt" | tr ' ' '\n' | sed -n 's/^EndTime=//p' | sort | tail -1)
merge_start=$(field "$merge_line" StartTime)
[[ ! "$merge_start" < "$last_end" ]] || fail "the merge job started at $merge_start, before the last shard ended ($last_end)"
[ "$merge_rc" = "$single_rc" ] ||
  fail "the merge job exits with ${merge_rc:-?}, the single run with ${single_rc:-?}: $(cat "$recipe"/slurm-"$merge_id".out 2>/dev/null)"

if same_junit_but_times "$recipe/out/junit.xml" "$single"; then
  note "merged JUnit of 4 Slurm shards = the single run's JUnit but for times ($(grep -c '<testcase' "$single") test cases)"
else
  fail "the merged JUnit ($recipe/out/junit.xml) differs from the single run's ($single)"
fi
[ -s "$recipe/out/junit.xml" ] && check_comparison_catches "$recipe/out/junit.xml" "$single" "$work/altered"
# Shard 4 lost: a merge of the other three must refuse.
(cd "$recipe" && build/bin/hyperdog merge out/shard-1 out/shard-2 out/shard-3 --junit "$work/three.xml") >"$work/three.out" 2>&1
rc=$?
[ $rc -eq 2 ] || fail "merge of 3 of 4 shards exits with $rc, expected 2: $(cat "$work/three.out")"

stop_cluster
finish 0
