#!/usr/bin/env bash
# Worst stack depth on Cortex-M0+ (-Os, -O2) and M4F (-O2), from GCC's -fcallgraph-info=su (frames of every function
# on the deepest call chain; libgcc helpers, which GCC cannot see, at their stack measured from libgcc's disassembly
# by libgcc-frames.sh; anything else without a frame, e.g. memset, as 64 bytes). Prints two markdown tables: each
# entry point of the firmware cost bench (tests/firmware/cost_entries.hpp), and the deepest public functions (in
# namespace qorient, not qorient::detail) of every instantiation the firmware self-tests make (math_selftest.cpp,
# groups_selftest.cpp, arcball_selftest.cpp when present). Exits 1 if any of them needs more than 512 bytes on M0+
# (the library's promise).
# Usage: stack-table.sh SOURCE_DIR [CXX [OBJDUMP]]
set -euo pipefail
src=$1
cxx=${2:-arm-none-eabi-g++}
objdump=${3:-arm-none-eabi-objdump}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
declare -A cpu=([m0plus]="-mcpu=cortex-m0plus -mthumb -mfloat-abi=soft"
  [m4f]="-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16")
simplify() {  # demangled labels -> short names
  sed -e 's/\tvoid cost::/\t/' -e 's/()$//' -e 's/qorient::fixed<short int, long int, 14>/q2_14/g' \
    -e 's/qorient::fixed<long int, long long int, 30>/q2_30/g' -e 's/qorient::fixed<long int, long long int, 16>/q16_16/g' \
    -e 's/\bfixed<short int, long int, 14>/q2_14/g' -e 's/\bfixed<long int, long long int, 30>/q2_30/g' \
    -e 's/\bfixed<long int, long long int, 16>/q16_16/g' -e 's/() \[with T = \(.*\)\]$/<\1>/'
}
compile() {  # target opt source -> .ci path
  local t=$1 o=$2 f=$3 out
  out="$tmp/$(basename "$f" .cpp)-$t$o"
  # shellcheck disable=SC2086
  (cd "$tmp" && "$cxx" ${cpu[$t]} "$o" -std=c++17 -Wno-psabi -ffreestanding -fno-exceptions -fno-rtti \
    -ffunction-sections -DQORIENT_FW_TARGET=1 -I"$src/lib/include" -I"$src/tests/firmware" \
    -I"$src/platform/include" -I"$src/platform/firmware/arcball-controller" -fcallgraph-info=su -c "$f" -o "$out.o")
  echo "$out.ci"
}
depths() {  # target roots-regex .ci files... -> "bytes<TAB>label" lines
  local t=$1 roots=$2
  shift 2
  [ -f "$tmp/lib-$t" ] ||
    # shellcheck disable=SC2086
    "$src/tests/firmware/libgcc-frames.sh" "$("$cxx" ${cpu[$t]} -print-libgcc-file-name)" "$objdump" > "$tmp/lib-$t"
  for ci in "$@"; do
    awk -v ROOTS="$roots" -v LIBGCC=64 -v LIBFRAMES="$tmp/lib-$t" -f "$src/tests/firmware/stack-depth.awk" "$ci"
  done
}
run() {  # target opt -> "bytes<TAB>name" lines of the cost entries
  local ci
  ci=$(compile "$1" "$2" "$src/tests/firmware/cost_bench.cpp")
  depths "$1" '(^|:)_ZN4cost' "$ci" | simplify | sort -t$'\t' -k2
}
public() {  # target opt -> "bytes<TAB>name" of the public functions the self-tests instantiate, deepest first
  local t=$1 o=$2 cis=() f
  for f in "$src/tests/firmware/math_selftest.cpp" "$src/tests/firmware/groups_selftest.cpp" \
    "$src/platform/firmware/arcball-controller/main.cpp"; do
    [ -f "$f" ] && cis+=("$(compile "$t" "$o" "$f")")
  done
  depths "$t" '(^|:)_ZN?K?7qorient' "${cis[@]}" | grep -v $'\t''[^(]*qorient::detail::' |
    sed -e 's/^\([0-9]*\)\t\(constexpr \)\{0,1\}\(static \)\{0,1\}[^(]* \(qorient::[^(]*\)(.*) \(const \)\{0,1\}\(noexcept \)\{0,1\}\[with \(.*\)\]$/\1\t\4 [\7]/' \
      -e 's/^\([0-9]*\)\t\(constexpr \)\{0,1\}[^(]* \(qorient::[^(]*\)(.*$/\1\t\3/' | simplify |
    sort -t$'\t' -k2,2 -u | sort -t$'\t' -k1,1nr
}
run m0plus -Os > "$tmp/a"
run m0plus -O2 > "$tmp/b"
run m4f -O2 > "$tmp/c"
echo "| entry point (cost_entries.hpp) | M0+ -Os | M0+ -O2 | M4F -O2 |"
echo "|---|---|---|---|"
paste "$tmp/a" "$tmp/b" "$tmp/c" | while IFS=$'\t' read -r a name b _ c _; do
  [ "$name" = "empty" ] || [ "$name" = "entries" ] || [ "$name" = "entry_count" ] && continue
  echo "| $name | $a | $b | $c |"
done
worst=$(cut -f1 "$tmp/a" "$tmp/b" | sort -n | tail -1)
echo
echo "Worst entry point on M0+: $worst bytes (limit 512)."
public m0plus -Os > "$tmp/pa"
public m0plus -O2 > "$tmp/pb"
n=$(cat "$tmp/pa" "$tmp/pb" | cut -f2 | sort -u | wc -l)
echo
echo "The ten deepest of the $n public function instantiations the firmware self-tests make (M0+; the worst of -Os"
echo "and -O2 first):"
echo
echo "| public function | M0+ -Os | M0+ -O2 |"
echo "|---|---|---|"
# (a function inlined everywhere at one level has no frame of its own there: "inlined")
awk -F'\t' 'FNR == 1 { f++ } { d[f, $2] = $1; n[$2] = 1 }
  END { for (k in n) { a = ((1, k) in d) ? d[1, k] : "inlined"; b = ((2, k) in d) ? d[2, k] : "inlined"
          m = (a + 0 > b + 0) ? a + 0 : b + 0; printf "%d\t| %s | %s | %s |\n", m, k, a, b } }' "$tmp/pa" "$tmp/pb" |
  sort -t$'\t' -k1,1nr | head -10 | cut -f2-
pworst=$(cut -f1 "$tmp/pa" "$tmp/pb" | sort -n | tail -1)
echo
echo "Worst public function on M0+: $pworst bytes (limit 512)."
status=0
[ "$worst" -le 512 ] && [ "$pworst" -le 512 ] || status=1
exit $status
