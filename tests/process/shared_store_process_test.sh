#!/usr/bin/env bash
# Several `dambreak serve` processes sharing one PostgreSQL database, as on several machines, on
# loopback against a throw-away cluster (postgres_cluster.sh):
#   (1) 20 small jobs spread over two servers; (2) kill -9 of a server while it runs a job: the
#   job completes on the other (the time from the death to the job running there is printed);
#   (3) a job cancelled through the server not running it; (4) a restart of both (SIGTERM) with
#   jobs queued and running; (5) every job terminal, none lost, both servers answering alike, and
#   the results equal to the file store's for the same case (wall-clock time and speed aside);
#   (6) the database stopped for longer than a lease while a job runs, then started again: the
#   servers answer 503 meanwhile, and the job runs again and completes.
# Exits 77 (skipped) where PostgreSQL's server is not installed.
set -euo pipefail
DAMBREAK=$1
CLUSTER=$2
work=$(mktemp -d)
chmod 755 "$work"  # the cluster's owner (postgres, when run as root) must reach its folder
cleanup() {
  kill -9 $(jobs -p) 2>/dev/null || true
  "$CLUSTER" stop "$work/pg" || true
  rm -rf "$work"
}
trap cleanup EXIT
cd "$work"
set +e
url=$("$CLUSTER" start "$work/pg" 2> cluster.err)
rc=$?
set -e
if [ $rc = 3 ]; then echo "SKIPPED: $(cat cluster.err)"; exit 77; fi
[ $rc = 0 ] || { cat cluster.err >&2; exit 1; }

A=18911 B=18912 F=18913
declare -A pid
start() {  # name port
  mkdir -p "$1"
  # One OpenMP thread each: two servers on two cores, as two machines would each use their own.
  # HTTP at the workers' priority: this test checks behaviour, and its polls would otherwise wait
  # behind two busy workers (nice 19 is for a server whose clients must not slow its runs).
  OMP_NUM_THREADS=1 "$DAMBREAK" serve --port "$2" --store "$url" --data-dir "$1" --server-name "$1" --lease-seconds 2 --workers 1 --http-nice 0 >> "$1/serve.log" 2>&1 &
  pid[$1]=$!
  for _ in $(seq 1 200); do curl -sf "http://127.0.0.1:$2/health" > /dev/null && return 0; sleep 0.05; done
  echo "server $1 did not come up" >&2; cat "$1/serve.log" >&2; return 1
}
field() { python3 -c "import json,sys; d=json.load(sys.stdin); print(d$1)"; }
doc() { curl -sf "http://127.0.0.1:$1/jobs/$2"; }
post() { curl -sf -X POST "http://127.0.0.1:$1/jobs" -d "$2" | field "['jobID']"; }
wait_for() {  # port id python-condition-on-d [seconds]
  local deadline=$(( $(date +%s) + ${4:-120} ))
  while [ "$(date +%s)" -lt $deadline ]; do
    doc "$1" "$2" | python3 -c "import json,sys; d=json.load(sys.stdin); sys.exit(0 if ($3) else 1)" && return 0
    sleep 0.2  # light polling: two servers' runs share the two cores with this script
  done
  echo "job $2 never met: $3; last: $(doc "$1" "$2")" >&2; return 1
}
small='{"preset": "martin-moyce", "set": {"time.end": 0.05}}'
# Long enough to be surely running when a server is killed or stopped: 4 s simulated took 2.0 s on
# one thread of an AVX-512 machine, and once ended before the kill -9 of section (2) reached it.
long='{"preset": "paper-obstacle-solid", "set": {"resolution.dx": 0.02, "time.end": 12.0}}'

start a $A
start b $B

# (1) 20 small jobs over both servers
t0=$(date +%s.%N)
ids=()
for i in $(seq 1 20); do ids+=("$(post $(( i % 2 ? A : B )) "$small")"); done
until [ "$(curl -sf "http://127.0.0.1:$A/jobs?status=successful" | field "['jobs'].__len__()")" = 20 ]; do sleep 0.2; done
for id in "${ids[@]}"; do wait_for $A "$id" "d['status'] == 'successful' and d['attempts'] == 1"; done
t1=$(date +%s.%N)
ran_a=0 ran_b=0
for id in "${ids[@]}"; do
  case $(doc $B "$id" | field "['server']") in a) ran_a=$((ran_a + 1)) ;; b) ran_b=$((ran_b + 1)) ;; esac
done
[ $((ran_a + ran_b)) = 20 ] && [ $ran_a -gt 0 ] && [ $ran_b -gt 0 ] || { echo "jobs not spread over both servers: a $ran_a, b $ran_b" >&2; exit 1; }
awk -v a="$t0" -v b="$t1" -v ra=$ran_a -v rb=$ran_b 'BEGIN { printf "20 small jobs on two servers: %.2f s, a ran %d, b ran %d (throughput: tests/bench/shared_store_throughput.sh)\n", b - a, ra, rb }'

# (2) kill -9 of the server running a job
victim_job=$(post $A "$long")
wait_for $A "$victim_job" "d['status'] == 'running' and d['steps'] > 0"
holder=$(doc $A "$victim_job" | field "['server']")
survivor=$([ "$holder" = a ] && echo b || echo a)
survivor_port=$([ "$survivor" = a ] && echo $A || echo $B)
kill -9 "${pid[$holder]}"
wait "${pid[$holder]}" 2> /dev/null || true
killed=$(date +%s.%N)
wait_for $survivor_port "$victim_job" "d['status'] == 'running' and d['server'] == '$survivor' and d['attempts'] == 2" 30
moved=$(date +%s.%N)
wait_for $survivor_port "$victim_job" "d['status'] == 'successful' and d['server'] == '$survivor'"
awk -v a="$killed" -v b="$moved" 'BEGIN { printf "kill -9: the job ran again on the other server %.2f s after the death (leases of 2 s)\n", b - a }'
start "$holder" $([ "$holder" = a ] && echo $A || echo $B)

# (3) cancellation through the server not running the job
cancel_job=$(post $A "$long")
wait_for $A "$cancel_job" "d['status'] == 'running' and d['steps'] > 0"
runner=$(doc $A "$cancel_job" | field "['server']")
other_port=$([ "$runner" = a ] && echo $B || echo $A)
asked=$(date +%s.%N)
curl -sf -X DELETE "http://127.0.0.1:$other_port/jobs/$cancel_job" > /dev/null
wait_for $other_port "$cancel_job" "d['status'] == 'dismissed' and d['simulated_time'] < 12.0" 10
done_at=$(date +%s.%N)
awk -v a="$asked" -v b="$done_at" -v r="$runner" 'BEGIN { printf "cancellation through the other server: dismissed on %s after %.3f s\n", r, b - a }'

# (4) a restart of both, with a job running and others queued
restart_jobs=("$(post $A "$long")" "$(post $B "$small")" "$(post $A "$small")" "$(post $B "$small")")
wait_for $A "${restart_jobs[0]}" "d['status'] == 'running' and d['steps'] > 0"
kill -TERM "${pid[a]}" "${pid[b]}"
wait "${pid[a]}" "${pid[b]}"
grep -q "queued again" a/serve.log b/serve.log || { echo "no running job was queued again at the stop" >&2; exit 1; }
start a $A
start b $B
for id in "${restart_jobs[@]}"; do wait_for $B "$id" "d['status'] == 'successful'"; done
echo "restart of both servers: the 4 jobs open at the stop all completed"

# (5) nothing lost, both answer alike, results equal to the file store's
list_a=$(curl -sf http://127.0.0.1:$A/jobs | python3 -c "import json,sys; print(sorted((j['jobID'], j['status']) for j in json.load(sys.stdin)['jobs']))")
list_b=$(curl -sf http://127.0.0.1:$B/jobs | python3 -c "import json,sys; print(sorted((j['jobID'], j['status']) for j in json.load(sys.stdin)['jobs']))")
[ "$list_a" = "$list_b" ] || { echo "the servers list different jobs" >&2; exit 1; }
echo "$list_a" | python3 -c "
import ast, sys
jobs = ast.literal_eval(sys.stdin.read())
assert len(jobs) == 26, f'{len(jobs)} jobs listed, 26 submitted'
open_ = [j for j in jobs if j[1] in ('accepted', 'running')]
assert not open_, f'jobs not terminal: {open_}'
assert sum(1 for j in jobs if j[1] == 'dismissed') == 1, jobs
print('26 jobs, all terminal:', sorted({s for _, s in jobs}))"
mkdir files
OMP_NUM_THREADS=1 "$DAMBREAK" serve --port $F --store files:files > files/serve.log 2>&1 &
for _ in $(seq 1 200); do curl -sf "http://127.0.0.1:$F/health" > /dev/null && break; sleep 0.05; done
reference=$(post $F "$small")
wait_for $F "$reference" "d['status'] == 'successful'"
strip='import json,sys
def clean(v):
    if isinstance(v, dict): return {k: clean(x) for k, x in v.items() if k not in ("wall_seconds", "particle_steps_per_second", "jobID", "href")}
    if isinstance(v, list): return [clean(x) for x in v]
    return v
print(json.dumps(clean(json.load(sys.stdin)), sort_keys=True))'
parts="results results/front results/validation results/stats"
want=$(for part in $parts; do curl -sf "http://127.0.0.1:$F/jobs/$reference/$part" | python3 -c "$strip"; done)
for id in "${ids[0]}" "${ids[1]}" "${restart_jobs[1]}"; do
  for port in $A $B; do
    got=$(for part in $parts; do curl -sf "http://127.0.0.1:$port/jobs/$id/$part" | python3 -c "$strip"; done)
    [ "$got" = "$want" ] || {
      echo "job $id on port $port: results differ from the file store's:" >&2
      python3 -c 'import json, sys
a, b = [[json.loads(line) for line in text.splitlines()] for text in sys.argv[1:3]]
def walk(x, y, path):
    if x == y: return
    if isinstance(x, dict) and isinstance(y, dict):
        for k in sorted(set(x) | set(y)): walk(x.get(k), y.get(k), path + "/" + k)
    elif isinstance(x, list) and isinstance(y, list) and len(x) == len(y):
        for i, (u, v) in enumerate(zip(x, y)): walk(u, v, path + "/" + str(i))
    else: print(" ", path, str(x)[:80], "vs", str(y)[:80], file=sys.stderr)
walk(a, b, "")' "$got" "$want"
      exit 1
    }
  done
done
echo "results equal to the file store's for the same case (3 jobs, read from both servers)"

# (6) the database away for longer than a lease while a job runs
outage_job=$(post $A "$long")
wait_for $A "$outage_job" "d['status'] == 'running' and d['steps'] > 0"
# Read through the server not running it (the one running it answers from its live record).
reader=$([ "$(doc $A "$outage_job" | field "['server']")" = a ] && echo $B || echo $A)
"$CLUSTER" down "$work/pg"
code=$(curl -s -o /dev/null -w '%{http_code}' "http://127.0.0.1:$reader/jobs/$outage_job")
[ "$code" = 503 ] || { echo "with the database down, a status read answered $code, not 503" >&2; exit 1; }
sleep 3
"$CLUSTER" up "$work/pg"
wait_for $reader "$outage_job" "d['status'] == 'successful' and d['attempts'] == 2"
echo "database down 3 s mid-run: 503 meanwhile, then the job ran again and completed (attempts 2)"
