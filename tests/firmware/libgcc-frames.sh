#!/usr/bin/env bash
# Stack bytes of each function in a libgcc archive (the helpers GCC's -fcallgraph-info cannot see into), from its
# disassembly: the pushes (push/stmdb sp!/vpush) and sp decrements of its own code plus the deepest libgcc function
# it calls or branches to. Symbols at the same address of the same object (aliases such as __aeabi_uidiv and
# __udivsi3, of which the disassembly labels one) get the same figure. Prints "name bytes" lines for
# stack-depth.awk (-v LIBFRAMES=file).
# Usage: libgcc-frames.sh LIBGCC_A OBJDUMP [NM]
set -euo pipefail
nm=${3:-${2%objdump}nm}
frames=$(mktemp)
trap 'rm -f "$frames"' EXIT
"$2" -d "$1" | awk '
  function regs(list,   n, i, p, a, b, parts) {  # count registers in "r4, r5, r8-r11, lr"
    n = 0; gsub(/ /, "", list); np = split(list, parts, ",")
    for (i = 1; i <= np; i++) {
      if (match(parts[i], /-/)) {
        a = substr(parts[i], 1, RSTART - 1); b = substr(parts[i], RSTART + 1)
        gsub(/[^0-9]/, "", a); gsub(/[^0-9]/, "", b); n += b - a + 1
      } else if (parts[i] != "") n++
    }
    return n
  }
  /^[0-9a-f]+ <[^>]+>:$/ { f = $2; gsub(/[<>:]/, "", f); own[f] += 0; next }
  f == "" { next }
  /\t(push|stmdb)(\.w)?\t/ && (/\tpush/ || /sp!/) { if (match($0, /\{[^}]*\}/)) own[f] += 4 * regs(substr($0, RSTART + 1, RLENGTH - 2)) }
  /\tvpush/ { if (match($0, /\{[^}]*\}/)) { l = substr($0, RSTART + 1, RLENGTH - 2); own[f] += (l ~ /d/ ? 8 : 4) * regs(l) } }
  /\tsub(\.w|w)?\t+sp, (sp, )?#/ { if (match($0, /#[0-9]+/)) own[f] += substr($0, RSTART + 1, RLENGTH - 1) + 0 }
  /\t(bl|blx|b|b\.w)\t+[0-9a-f]+ <[^>+]+>/ { if (match($0, /<[^>+]+>/)) { c = substr($0, RSTART + 1, RLENGTH - 2); if (c != f) calls[f] = calls[f] " " c } }
  function depth(n,   i, m, d, best, k) {
    if (n in memo) return memo[n]
    if (n in busy) return 0
    busy[n] = 1; best = 0
    m = split(calls[n], k, " ")
    for (i = 1; i <= m; i++) if (k[i] in own) { d = depth(k[i]); if (d > best) best = d }
    delete busy[n]
    return memo[n] = own[n] + best
  }
  END { for (n in own) print n, depth(n) }' > "$frames"
cat "$frames"
# aliases: "archive:object:address type name" lines, grouped by object and address
"$nm" -A --defined-only "$1" 2>/dev/null | awk -v F="$frames" '
  BEGIN { while ((getline l < F) > 0) { split(l, kv, " "); fr[kv[1]] = kv[2] } }
  NF == 3 && $2 ~ /^[TtW]$/ { n = split($1, p, ":"); key = p[n - 1] ":" p[n]; names[key] = names[key] " " $3 }
  END {
    for (k in names) {
      m = split(names[k], nm, " "); best = -1
      for (i = 1; i <= m; i++) if ((nm[i] in fr) && fr[nm[i]] + 0 > best) best = fr[nm[i]] + 0
      if (best < 0) continue
      for (i = 1; i <= m; i++) if (!(nm[i] in fr)) { print nm[i], best; fr[nm[i]] = best }
    }
  }'
