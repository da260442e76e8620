#!/usr/bin/env bash
# Worst stack depth of each public entry point measured by the firmware cost bench (tests/firmware/cost_entries.hpp)
# on Cortex-M0+ at -Os and -O2 and M4F at -O2, from GCC's -fcallgraph-info=su (frames of every function on the
# deepest call chain; libgcc helpers, which GCC cannot see, at their stack measured from libgcc's disassembly by
# libgcc-frames.sh; anything else without a frame, e.g. memset, as 64 bytes). Prints a markdown table
# and exits 1 if an entry needs more than 512 bytes on M0+ (the library's promise).
# Usage: stack-table.sh SOURCE_DIR [CXX [OBJDUMP]]
set -euo pipefail
src=$1
cxx=${2:-arm-none-eabi-g++}
objdump=${3:-arm-none-eabi-objdump}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
declare -A cpu=([m0plus]="-mcpu=cortex-m0plus -mthumb -mfloat-abi=soft"
  [m4f]="-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16")
run() {  # target opt -> "bytes<TAB>name" lines
  local t=$1 o=$2
  # shellcheck disable=SC2086
  (cd "$tmp" && "$cxx" ${cpu[$t]} "$o" -std=c++17 -Wno-psabi -ffreestanding -fno-exceptions -fno-rtti \
    -ffunction-sections -DQORIENT_FW_TARGET=1 -I"$src/lib/include" -I"$src/tests/firmware" \
    -fcallgraph-info=su -c "$src/tests/firmware/cost_bench.cpp" -o "cb-$t$o.o")
  # shellcheck disable=SC2086
  "$src/tests/firmware/libgcc-frames.sh" "$("$cxx" ${cpu[$t]} -print-libgcc-file-name)" "$objdump" > "$tmp/lib-$t"
  awk -v ROOTS='(^|:)_ZN4cost' -v LIBGCC=64 -v LIBFRAMES="$tmp/lib-$t" -f "$src/tests/firmware/stack-depth.awk" \
    "$tmp/cb-$t$o.ci" |
    sed -e 's/\tvoid cost::/\t/' -e 's/()$//' -e 's/qorient::fixed<short int, long int, 14>/q2_14/' \
      -e 's/qorient::fixed<long int, long long int, 30>/q2_30/' -e 's/qorient::fixed<long int, long long int, 16>/q16_16/' \
      -e 's/() \[with T = \(.*\)\]$/<\1>/' | sort -t$'\t' -k2
}
run m0plus -Os > "$tmp/a"
run m0plus -O2 > "$tmp/b"
run m4f -O2 > "$tmp/c"
echo "| entry point (cost_entries.hpp) | M0+ -Os | M0+ -O2 | M4F -O2 |"
echo "|---|---|---|---|"
status=0
paste "$tmp/a" "$tmp/b" "$tmp/c" | while IFS=$'\t' read -r a name b _ c _; do
  [ "$name" = "empty" ] || [ "$name" = "entries" ] || [ "$name" = "entry_count" ] && continue
  echo "| $name | $a | $b | $c |"
done
worst=$(cut -f1 "$tmp/a" "$tmp/b" | sort -n | tail -1)
echo
echo "Worst on M0+: $worst bytes (limit 512)."
[ "$worst" -le 512 ] || status=1
exit $status
