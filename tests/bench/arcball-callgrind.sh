#!/usr/bin/env bash
# x86 instructions per arcball drag update (projection + rotation + composition, plus the call) counted with
# valgrind --tool=callgrind: runs qorient_arcball_callgrind with N1 and N2 updates and divides the difference of the
# totals by N2 - N1, so start-up and setup cancel. Target (issue 5): <= 200 per q2_30 update.
#   tests/bench/arcball-callgrind.sh build/arcball-rel
set -euo pipefail
build=${1:-build/arcball-rel}
exe="$build/tests/bench/qorient_arcball_callgrind"
n1=2000
n2=12000
count() {
  local out
  out=$(mktemp)
  valgrind --tool=callgrind --callgrind-out-file="$out" "$exe" "$1" "$2" "$3" >/dev/null 2>&1
  awk '/^summary:/ {print $2}' "$out"
  rm -f "$out"
}
printf '| kind | region | x86 instructions per update |\n|---|---|---|\n'
for kind in q2_30 q16_16 float eigen; do
  for region in mixed inside sheet; do
    a=$(count "$kind" "$region" "$n1")
    b=$(count "$kind" "$region" "$n2")
    printf '| %s | %s | %s |\n' "$kind" "$region" "$(awk -v a="$a" -v b="$b" -v n=$((n2 - n1)) 'BEGIN {printf "%.1f", (b - a) / n}')"
  done
done
