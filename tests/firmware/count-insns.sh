#!/usr/bin/env bash
# Runs a cost_bench image twice under QEMU with the instruction-count plugin and prints a markdown table:
# entry | instructions (minus the empty entry). Fails if the two runs differ (counts must be deterministic).
# Usage: count-insns.sh QEMU MACHINE ELF PLUGIN NM [TITLE]
set -euo pipefail
qemu=$1 machine=$2 elf=$3 plugin=$4 nm=$5 title=${6:-$machine}
addr() { "$nm" "$elf" | awk -v s="$1" '$3 == s { print "0x" $1 }'; }
begin=$(addr qorient_mark_begin)
end=$(addr qorient_mark_end)
[ -n "$begin" ] && [ -n "$end" ] || { echo "count-insns: markers not found in $elf" >&2; exit 1; }
run() {
  local out
  out=$(timeout 120 "$qemu" -M "$machine" -nographic -monitor none -serial none \
    -semihosting-config enable=on,target=native -d plugin -plugin "$plugin,begin=$begin,end=$end" -kernel "$elf" 2>&1)
  printf '%s\n' "$out"
}
a=$(run)
b=$(run)
if [ "$a" != "$b" ]; then
  echo "count-insns: two runs gave different output" >&2
  diff <(printf '%s\n' "$a") <(printf '%s\n' "$b") >&2 || true
  exit 1
fi
mapfile -t names < <(printf '%s\n' "$a" | sed -n 's/^entry //p')
mapfile -t counts < <(printf '%s\n' "$a" | sed -n 's/^segment [0-9]*: //p')
if [ "${#names[@]}" -ne "${#counts[@]}" ] || [ "${#names[@]}" -eq 0 ]; then
  echo "count-insns: ${#names[@]} entries but ${#counts[@]} segments" >&2
  printf '%s\n' "$a" >&2
  exit 1
fi
base=${counts[0]}
echo "| operation | $title |"
echo "|---|---|"
for i in "${!names[@]}"; do
  [ "$i" -eq 0 ] && continue
  echo "| ${names[$i]} | $((counts[i] - base)) |"
done
