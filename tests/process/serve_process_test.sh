#!/usr/bin/env bash
# The service as a separate process: (1) the README's curl session exactly as written, against
# `dambreak serve` with its defaults (127.0.0.1:8080) in a fresh folder; (2) kill -9 while a job
# runs, restart on the same data folder: the finished job keeps its results, the running one is
# failed as "interrupted", and the time from restart to serving old results is printed; (3) bearer
# tokens beyond loopback: no start without them, 401 without one, a file or the variable.
set -euo pipefail
DAMBREAK=$1
README=$2
work=$(mktemp -d)
trap 'kill -9 $(jobs -p) 2>/dev/null || true; rm -rf "$work"' EXIT
cd "$work"

wait_up() {  # port
  for _ in $(seq 1 200); do curl -sf "http://127.0.0.1:$1/health" >/dev/null && return 0; sleep 0.05; done
  echo "server on port $1 did not come up" >&2; return 1
}

# (1) README session
"$DAMBREAK" serve > serve.log 2>&1 &
server=$!
wait_up 8080
sed -n '/<!-- curl-session:start -->/,/<!-- curl-session:end -->/p' "$README" | sed '/^<!--/d;/^```/d' > session.sh
test -s session.sh
timeout 120 bash -euo pipefail session.sh > session.out
grep -q '"reference":"stoker"' session.out
kill -INT $server
wait $server
grep -q "stopped" serve.log
echo "README curl session: ok ($(grep -c '^curl' session.sh) commands)"

# (2) kill -9 and restart
port=18765
"$DAMBREAK" serve --port $port --data-dir store > store1.log 2>&1 &
server=$!
wait_up $port
curl -sf -X POST http://127.0.0.1:$port/jobs -d '{"preset": "martin-moyce", "set": {"time.end": 0.05}}' > /dev/null
until curl -sf http://127.0.0.1:$port/jobs/job-000001 | grep -q '"status":"successful"'; do sleep 0.1; done
before=$(curl -sf http://127.0.0.1:$port/jobs/job-000001/results/validation)
curl -sf -X POST http://127.0.0.1:$port/jobs -d '{"preset": "paper-obstacle-solid", "set": {"resolution.dx": 0.01, "time.end": 5.0}}' > /dev/null
# wait for its first results snapshot (written with each progress update, every second)
until curl -sf http://127.0.0.1:$port/jobs/job-000002 | grep -q '"steps":[1-9]'; do sleep 0.1; done
kill -9 $server
wait $server 2>/dev/null || true
start=$(date +%s.%N)
"$DAMBREAK" serve --port $port --data-dir store > store2.log 2>&1 &
server=$!
wait_up $port
after=$(curl -sf http://127.0.0.1:$port/jobs/job-000001/results/validation)
ready=$(date +%s.%N)
[ "$before" = "$after" ] || { echo "results changed across the restart" >&2; exit 1; }
doc=$(curl -sf http://127.0.0.1:$port/jobs/job-000002)
echo "$doc" | grep -q '"status":"failed"' || { echo "running job not failed after kill -9: $doc" >&2; exit 1; }
echo "$doc" | grep -q 'interrupted' || { echo "no interrupted reason: $doc" >&2; exit 1; }
curl -sf http://127.0.0.1:$port/jobs/job-000002/results/front | grep -q '"t":\[0.0' || { echo "partial results lost" >&2; exit 1; }
kill -TERM $server
wait $server
awk -v a="$start" -v b="$ready" 'BEGIN { printf "kill -9 restart: ok; old results served %.3f s after the restart\n", b - a }'

# (3) authentication beyond loopback
code() { curl -s -o /dev/null -w '%{http_code}' "$@"; }
if "$DAMBREAK" serve --host 0.0.0.0 --port 18766 --data-dir auth > auth0.log 2>&1; then
  echo "serve started on 0.0.0.0 without tokens" >&2; exit 1
fi
grep -q "no token guards it" auth0.log || { cat auth0.log >&2; exit 1; }
printf '# one token a line\n\ntok-0123456789abcdef\n' > tokens
"$DAMBREAK" serve --host 0.0.0.0 --port 18766 --data-dir auth --token-file tokens > auth1.log 2>&1 &
server=$!
wait_up 18766  # /health needs no token
[ "$(code http://127.0.0.1:18766/jobs)" = 401 ] || { echo "no 401 without a token" >&2; exit 1; }
curl -s -D - -o /dev/null http://127.0.0.1:18766/jobs | grep -qi '^WWW-Authenticate: Bearer' || { echo "no WWW-Authenticate" >&2; exit 1; }
[ "$(code -H 'Authorization: Bearer tok-0123456789abcdeX' http://127.0.0.1:18766/jobs)" = 401 ] || { echo "wrong token served" >&2; exit 1; }
[ "$(code -H 'Authorization: Bearer tok-0123456789abcdef' http://127.0.0.1:18766/jobs)" = 200 ] || { echo "right token refused" >&2; exit 1; }
kill -TERM $server
wait $server
DAMBREAK_TOKEN=env-0123456789abcdef "$DAMBREAK" serve --host 0.0.0.0 --port 18767 --data-dir auth > auth2.log 2>&1 &
server=$!
wait_up 18767
[ "$(code http://127.0.0.1:18767/presets)" = 401 ] || { echo "no 401 with DAMBREAK_TOKEN set" >&2; exit 1; }
[ "$(code -H 'Authorization: Bearer env-0123456789abcdef' http://127.0.0.1:18767/presets)" = 200 ] || { echo "DAMBREAK_TOKEN refused" >&2; exit 1; }
kill -TERM $server
wait $server
"$DAMBREAK" serve --host 0.0.0.0 --port 18768 --data-dir auth --insecure > auth3.log 2>&1 &
server=$!
wait_up 18768
[ "$(code http://127.0.0.1:18768/jobs)" = 200 ] || { echo "--insecure did not serve" >&2; exit 1; }
kill -TERM $server
wait $server
echo "bearer tokens: ok (refused unguarded start, 401 without or with a wrong token, file and variable, --insecure)"
