#!/usr/bin/env bash
# Code size of each library function group (tests/firmware/size/*.cpp) for Cortex-M0+ and M4F at -Os and -O2:
# .text bytes of the group's object (all inline library code it instantiates), and .data + .bss, which must be 0
# (the library has no mutable or static state). Prints a markdown table; exits 1 if any .data/.bss is non-zero.
# Usage: size-table.sh SOURCE_DIR [CXX]   (CXX defaults to arm-none-eabi-g++)
set -euo pipefail
src=$1
cxx=${2:-arm-none-eabi-g++}
size=${cxx%g++}size
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
declare -A cpu=([m0plus]="-mcpu=cortex-m0plus -mthumb -mfloat-abi=soft"
  [m4f]="-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16")
status=0
echo "| group | M0+ -Os | M0+ -O2 | M4F -Os | M4F -O2 | .data+.bss |"
echo "|---|---|---|---|---|---|"
for f in "$src"/tests/firmware/size/*.cpp; do
  g=$(basename "$f" .cpp)
  row="| $g"
  db=0
  for t in m0plus m4f; do
    for o in -Os -O2; do
      obj="$tmp/$g-$t$o.o"
      # shellcheck disable=SC2086
      "$cxx" ${cpu[$t]} $o -std=c++17 -ffp-contract=off -Wno-psabi -ffreestanding -fno-exceptions -fno-rtti \
        -ffunction-sections -fdata-sections -I"$src/lib/include" -c "$f" -o "$obj"
      read -r text data bss _ < <("$size" "$obj" | tail -1)
      row="$row | $text"
      db=$((db + data + bss))
    done
  done
  echo "$row | $db |"
  [ "$db" -eq 0 ] || status=1
done
exit $status
