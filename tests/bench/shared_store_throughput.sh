#!/usr/bin/env bash
# Benchmark, not a test (timings): the shared PostgreSQL store on this machine.
#   (1) jobs a minute for a batch of small cases, queued first through an HTTP-only server
#       (--workers 0), then run by one server (OpenMP on every core, and on one core) or by two
#       servers (one core each), from the workers' start to the last job's end;
#   (2) the time from a server's kill -9 to its job running on another, with the default lease;
#   (3) the database's cost on one job's run time against the file store, runs alternated.
# usage: tests/bench/shared_store_throughput.sh build/dambreak [jobs=40] [repeats=3]
set -euo pipefail
DAMBREAK=$(realpath "$1")
JOBS=${2:-40}
REPEATS=${3:-3}
CLUSTER=$(dirname "$(realpath "$0")")/../support/postgres_cluster.sh
work=$(mktemp -d)
chmod 755 "$work"
trap 'kill -9 $(jobs -p) 2>/dev/null || true; "$CLUSTER" stop "$work/pg" || true; rm -rf "$work"' EXIT
cd "$work"
url=$("$CLUSTER" start "$work/pg")
database() { psql -qAt "$url" -c "CREATE DATABASE $1" > /dev/null; echo "${url/\/postgres\?/\/$1?}"; }
up() { for _ in $(seq 1 400); do curl -sf "http://127.0.0.1:$1/health" > /dev/null && return 0; sleep 0.05; done; return 1; }
count() { curl -sf "http://127.0.0.1:$1/jobs?status=$2" | python3 -c "import json,sys; print(len(json.load(sys.stdin)['jobs']))"; }
small='{"preset": "martin-moyce", "set": {"time.end": 0.05}}'

batch() {  # label threads servers
  local db; db=$(database "batch_$2_$3")
  mkdir -p "front_$2_$3"
  "$DAMBREAK" serve --port 19000 --store "$db" --data-dir "front_$2_$3" --workers 0 --server-name front > "front_$2_$3/log" 2>&1 &
  local front=$!
  up 19000
  for _ in $(seq 1 "$JOBS"); do curl -sf -X POST http://127.0.0.1:19000/jobs -d "$small" > /dev/null; done
  local t0; t0=$(date +%s.%N)
  local pids=()
  for k in $(seq 1 "$3"); do
    mkdir -p "w_$2_$3_$k"
    OMP_NUM_THREADS=$2 "$DAMBREAK" serve --port $((19000 + k)) --store "$db" --data-dir "w_$2_$3_$k" --server-name "w$k" > "w_$2_$3_$k/log" 2>&1 &
    pids+=($!)
  done
  until [ "$(count 19000 successful)" = "$JOBS" ]; do sleep 0.5; done
  local t1; t1=$(date +%s.%N)
  kill -TERM "${pids[@]}" $front
  wait "${pids[@]}" $front 2> /dev/null || true
  awk -v a="$t0" -v b="$t1" -v n="$JOBS" -v l="$1" 'BEGIN { printf "| %s | %d | %.2f | %.0f |\n", l, n, b - a, n * 60 / (b - a) }'
}

echo "## (1) A batch of small cases (martin-moyce, 0.05 s simulated)"
echo
echo "| servers | jobs | seconds | jobs a minute |"
echo "| --- | --- | --- | --- |"
batch "1 server, 2 OpenMP threads" 2 1
batch "1 server, 1 OpenMP thread" 1 1
batch "2 servers, 1 OpenMP thread each" 1 2
batch "2 servers, 2 OpenMP threads each" 2 2
echo

echo "## (2) kill -9 of the server running a job, default lease (5 s)"
db=$(database failover)
mkdir -p fa fb
"$DAMBREAK" serve --port 19011 --store "$db" --data-dir fa --server-name fa > fa/log 2>&1 &
pa=$!
"$DAMBREAK" serve --port 19012 --store "$db" --data-dir fb --server-name fb > fb/log 2>&1 &
pb=$!
up 19011
up 19012
id=$(curl -sf -X POST http://127.0.0.1:19011/jobs -d '{"preset": "paper-obstacle-solid", "set": {"resolution.dx": 0.02, "time.end": 5.0}}' |
  python3 -c "import json,sys; print(json.load(sys.stdin)['jobID'])")
field() { curl -sf "http://127.0.0.1:$1/jobs/$id" | python3 -c "import json,sys; d=json.load(sys.stdin); print(d['status'], d['server'], d['attempts'])"; }
until field 19011 | grep -q "^running"; do sleep 0.1; done
holder=$(field 19011 | cut -d' ' -f2)
[ "$holder" = fa ] && { victim=$pa; survivor=19012; other=fb; } || { victim=$pb; survivor=19011; other=fa; }
kill -9 $victim
t0=$(date +%s.%N)
until [ "$(field $survivor)" = "running $other 2" ]; do sleep 0.05; done
t1=$(date +%s.%N)
awk -v a="$t0" -v b="$t1" 'BEGIN { printf "the job ran again on the other server %.2f s after the death\n\n", b - a }'
kill -TERM $pa $pb 2> /dev/null || true
wait $pa $pb 2> /dev/null || true

echo "## (3) One job's run time, file store against PostgreSQL (alternated, one at a time)"
db=$(database overhead)
mkdir -p ofiles opg
"$DAMBREAK" serve --port 19021 --store files:ofiles > ofiles/log 2>&1 &
pf=$!
"$DAMBREAK" serve --port 19022 --store "$db" --data-dir opg --server-name opg > opg/log 2>&1 &
pp=$!
up 19021
up 19022
case='{"preset": "paper-obstacle-solid", "set": {"resolution.dx": 0.02, "time.end": 1.5, "outputs.frames.every": 0.1}}'
run_once() {  # port -> seconds from started to finished
  local id
  id=$(curl -sf -X POST "http://127.0.0.1:$1/jobs" -d "$case" | python3 -c "import json,sys; print(json.load(sys.stdin)['jobID'])")
  until curl -sf "http://127.0.0.1:$1/jobs/$id" | grep -q '"status":"successful"'; do sleep 0.2; done
  curl -sf "http://127.0.0.1:$1/jobs/$id" | python3 -c "
import json, sys, datetime
d = json.load(sys.stdin)
t = lambda s: datetime.datetime.fromisoformat(s.replace('Z', '+00:00'))
print('%.3f' % (t(d['finished']) - t(d['started'])).total_seconds())"
}
files=() shared=()
for _ in $(seq 1 "$REPEATS"); do
  files+=("$(run_once 19021)")
  shared+=("$(run_once 19022)")
done
python3 -c "
import statistics, sys
f = [float(x) for x in sys.argv[1].split()]; p = [float(x) for x in sys.argv[2].split()]
print('file store: ', ' '.join('%.3f' % x for x in f), 's; median %.3f' % statistics.median(f))
print('PostgreSQL: ', ' '.join('%.3f' % x for x in p), 's; median %.3f' % statistics.median(p))
print('PostgreSQL / files: %.3f' % (statistics.median(p) / statistics.median(f)))" "${files[*]}" "${shared[*]}"
