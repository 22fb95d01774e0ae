#!/bin/bash
# Usage: run_case.sh DP TIMEMAX OUTDIR [TIMEOUT]
#   DP       particle spacing (e.g. 0.04 / 0.02 / 0.01)
#   TIMEMAX  simulated time [s] (e.g. 6.0, 0.5)
#   OUTDIR   output directory (deleted and recreated)
#   TIMEOUT  particle-output interval [s] (default 0.1)
# Env: OMPTHREADS (default 2), DSPH_EXTRA (extra DualSPHysics options), GENCASE_ONLY=1 (skip the run).
# Runs GenCase then DualSPHysics 5.4 CPU, each under /usr/bin/time -v (README.md says how to build them).
set -euo pipefail
if [ $# -lt 3 ]; then sed -n 2,9p "$0"; exit 2; fi
DP=$1; TMAX=$2; OUT=$3; TOUT=${4:-0.1}; THREADS=${OMPTHREADS:-2}
HERE=$(cd "$(dirname "$0")" && pwd)
GENCASE=${GENCASE:?set GENCASE to a GenCase_linux64 binary}
DSPH=${DSPH_HOME:?set DSPH_HOME to the DualSPHysics checkout}/bin/linux/DualSPHysics5.4CPU_linux64
DEF=$HERE/Spheric2_Def.xml
NAME=Spheric2
rm -rf "$OUT"; mkdir -p "$OUT"; OUT=$(cd "$OUT" && pwd)
PX=$(awk -v d="$DP" 'BEGIN{printf "%.6g", 2.3955-2.8*d}')   # P1/P3 probe x: 2h upstream of the box face
# Case definition for this run: only DPV, TimeMax and TimeOut change.
sed -e "s|<newvarcte DPV=\"[^\"]*\"|<newvarcte DPV=\"$DP\"|" \
    -e "s|<point x=\"[^\"]*\" y=\"0.529\"|<point x=\"$PX\" y=\"0.529\"|" \
    -e "s|<parameter key=\"TimeMax\" value=\"[^\"]*\"|<parameter key=\"TimeMax\" value=\"$TMAX\"|" \
    -e "s|<parameter key=\"TimeOut\" value=\"[^\"]*\"|<parameter key=\"TimeOut\" value=\"$TOUT\"|" \
    "$DEF" > "$OUT/${NAME}_Def.xml"
export LD_LIBRARY_PATH=$DSPH_HOME/bin/linux${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}
export OMP_NUM_THREADS=$THREADS
cd "$OUT"
echo "== GenCase dp=$DP" | tee gencase.log
/usr/bin/time -v -o time_gencase.txt "$GENCASE" ${NAME}_Def "$OUT/case/$NAME" -save:all >> gencase.log 2>&1 \
  || { tail -20 gencase.log; exit 1; }
grep -E "block\[|Total particles" gencase.log
[ "${GENCASE_ONLY:-0}" = 1 ] && exit 0
echo "== DualSPHysics CPU tmax=$TMAX tout=$TOUT threads=$THREADS"
/usr/bin/time -v -o time_dsph.txt "$DSPH" "$OUT/case/$NAME" "$OUT" -cpu -ompthreads:$THREADS -svres:1 ${DSPH_EXTRA:-} \
  > dsph_stdout.log 2>&1 || { tail -30 dsph_stdout.log; exit 1; }
grep -E "Elapsed \(wall|Maximum resident" time_gencase.txt time_dsph.txt
tail -25 "$OUT/Run.out" 2>/dev/null || tail -25 dsph_stdout.log
