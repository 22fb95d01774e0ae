#!/usr/bin/env bash
# Bounded libFuzzer run: KIND is case_parser (seeded with the presets' JSON) or http_request
# (seeded with raw requests: the README's curl session, every preset POSTed, every route on the
# finished job the harness holds, token and pipelined variants). Finds are kept in
# tests/fuzz/regressions/KIND/ and replayed first.
set -euo pipefail
KIND=$1; FUZZER=$2; DAMBREAK=$3; SECONDS_BUDGET=${4:-60}
here=$(cd "$(dirname "$0")" && pwd)
regressions="$here/regressions/$KIND"
corpus=$(mktemp -d)
trap 'rm -rf "$corpus"' EXIT

# An HTTP request as the harness takes it: a first byte choosing the server (0: open, 1: asks
# for a token), then the bytes on the wire.
request() {  # file server method path [body [extra header]]
  local file=$1 server=$2 method=$3 path=$4 body=${5:-} extra=${6:-}
  {
    printf "\\x0$server"
    printf '%s %s HTTP/1.1\r\nHost: 127.0.0.1\r\n' "$method" "$path"
    [ -n "$extra" ] && printf '%s\r\n' "$extra"
    [ -n "$body" ] && printf 'Content-Type: application/json\r\nContent-Length: %d\r\n' "${#body}"
    printf '\r\n%s' "$body"
  } > "$corpus/$file"
}

case "$KIND" in
  case_parser)
    for name in $("$DAMBREAK" presets); do "$DAMBREAK" presets "$name" > "$corpus/$name.json"; done
    max_len=4096 ;;
  http_request)
    # The README's curl session.
    request readme-health 0 GET /health
    request readme-presets 0 GET /presets
    request readme-post 0 POST /jobs '{"preset": "stoker", "set": {"resolution.dx": 0.04}}'
    request readme-status 0 GET /jobs/job-000001
    request readme-results 0 GET /jobs/job-000001/results
    request readme-validation 0 GET /jobs/job-000001/results/validation
    for name in $("$DAMBREAK" presets); do
      request "post-$name" 0 POST /jobs "$("$DAMBREAK" presets "$name" | tr -d '\n')"
      request "preset-$name" 0 GET "/presets/$name"
    done
    request post-set 0 POST /jobs '{"preset": "ritter", "set": {"time.end": 0.1, "outputs.front.every": 0.01}}'
    for part in front gauges pressure energy splash runup wall_pressure cavities validation stats frames; do
      request "part-$part" 0 GET "/jobs/job-000001/results/$part"
      request "csv-$part" 0 GET "/jobs/job-000001/results/$part?format=csv"
    done
    request csv-accept 0 GET /jobs/job-000001/results/gauges '' 'Accept: text/csv' 
    request frame 0 GET '/jobs/job-000001/results/frames/1?fields=x,y,p'
    request frame-png 0 GET '/jobs/job-000001/results/frames/0.png?color=speed'
    request frame-vtu 0 GET '/jobs/job-000001/results/frames/1.vtu'
    request animation 0 GET '/jobs/job-000001/results/animation.gif?color=p&scale=percentile&width=200&fps=5'
    # Study requests that the parser refuses (a valid one would calibrate on the case, seconds under ASan).
    request study-no-ladder 0 POST /studies '{"preset": "ritter", "variants": {"integrator": ["beeman"]}}'
    request study-bad-dx 0 POST /studies '{"preset": "ritter", "dx": [0.02, 0.04]}'
    request study-list 0 GET /studies
    request study-one 0 GET /studies/study-000001
    for plot in front energy pressure_history; do request "plot-$plot" 0 GET "/jobs/job-000001/results/$plot.svg"; done
    request plot-wall 0 GET '/jobs/job-000001/results/wall_pressure.svg?t=0.05'
    request compare 0 GET '/compare?a=job-000001&b=job-000001'
    request list 0 GET '/jobs?status=successful&limit=2&next=job-000000'
    request openapi 0 GET /openapi.json
    request delete 0 DELETE /jobs/job-000002
    request token 1 GET /jobs '' 'Authorization: Bearer fuzz-token-0123456789'
    request no-token 1 GET /jobs/job-000001/results
    { printf '\x00'; printf 'GET /health HTTP/1.1\r\nHost: a\r\n\r\nGET /jobs/job-000001 HTTP/1.1\r\nHost: a\r\n\r\n'; } > "$corpus/pipelined"
    max_len=8192 ;;
  *) echo "unknown fuzz kind '$KIND'" >&2; exit 2 ;;
esac

mkdir -p "$regressions"
if compgen -G "$regressions/[!.]*" > /dev/null; then "$FUZZER" "$regressions"/[!.]*; fi
"$FUZZER" -max_total_time="$SECONDS_BUDGET" -max_len=$max_len -timeout=10 -artifact_prefix="$regressions/" "$corpus"
