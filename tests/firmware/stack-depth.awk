# Worst stack depth of each function in a GCC -fcallgraph-info=su graph (.ci files): its own frame plus the
# deepest callee chain. Functions without a size (libgcc helpers: "<built-in>") count their measured stack from
# -v LIBFRAMES=file ("name bytes", libgcc-frames.sh), else LIBGCC bytes (-v LIBGCC=N).
# Prints "depth<TAB>label" for each node whose title matches -v ROOTS=regex. Recursion is reported as an error.
function depth(n,   i, c, d, best) {
  if (n in memo) return memo[n]
  if (n in onstack) { cycle = cycle " " n; return 0 }
  onstack[n] = 1
  best = 0
  for (i = 1; i <= ncallee[n]; i++) {
    c = callee[n, i]
    d = depth(c)
    if (d > best) best = d
  }
  delete onstack[n]
  memo[n] = (n in frame ? frame[n] : (n in libframe ? libframe[n] : LIBGCC)) + best
  return memo[n]
}
BEGIN {
  # Measured stack of libgcc helpers (libgcc-frames.sh: "name bytes"); others count LIBGCC bytes.
  if (LIBFRAMES != "") while ((getline line < LIBFRAMES) > 0) { split(line, kv, " "); libframe[kv[1]] = kv[2] + 0 }
}
/^node:/ {
  t = $0; sub(/.*title: "/, "", t); sub(/".*/, "", t)
  l = $0; sub(/.*label: "/, "", l); sub(/\\n.*/, "", l)
  label[t] = l
  if (match($0, /[0-9]+ bytes/)) frame[t] = substr($0, RSTART, RLENGTH) + 0
}
/^edge:/ {
  s = $0; sub(/.*sourcename: "/, "", s); sub(/".*/, "", s)
  d = $0; sub(/.*targetname: "/, "", d); sub(/".*/, "", d)
  if (!((s, d) in seen)) { seen[s, d] = 1; callee[s, ++ncallee[s]] = d }
}
END {
  for (t in label) if (t ~ ROOTS) printf "%d\t%s\n", depth(t), label[t]
  if (cycle != "") { print "recursion through:" cycle > "/dev/stderr"; exit 1 }
}
