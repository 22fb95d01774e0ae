#!/usr/bin/env bash
# Bounded libFuzzer run on the case parser, seeded with the presets; crashes found are kept in
# tests/fuzz/regressions/ and replayed first.
set -euo pipefail
FUZZER=$1; DAMBREAK=$2; SECONDS_BUDGET=${3:-60}
here=$(cd "$(dirname "$0")" && pwd)
corpus=$(mktemp -d)
trap 'rm -rf "$corpus"' EXIT
for name in $("$DAMBREAK" presets); do "$DAMBREAK" presets "$name" > "$corpus/$name.json"; done
if compgen -G "$here/regressions/*" > /dev/null; then "$FUZZER" "$here"/regressions/*; fi
"$FUZZER" -max_total_time="$SECONDS_BUDGET" -max_len=4096 -timeout=10 -artifact_prefix="$here/regressions/" "$corpus"
