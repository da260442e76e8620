#!/usr/bin/env bash
# Fails if a firmware image references or defines heap, exception, C++ runtime, printf-family, abort or libm
# symbols. Usage: check-symbols.sh NM IMAGE
set -euo pipefail
nm=$1
image=$2
syms=$("$nm" "$image" | awk '{print $NF}')
forbidden='^(malloc|free|calloc|realloc|_sbrk|_sbrk_r|_malloc_r|_free_r|abort|_Znw.*|_Zna.*|_Zdl.*|_Zda.*|__cxa_.*|__gxx_personality.*|_Unwind_.*|.*printf|puts|putchar|fputs|fwrite|_write|_exit|exit|(sqrt|cbrt|hypot|sin|cos|tan|asin|acos|atan|atan2|sinh|cosh|tanh|exp|exp2|expm1|log|log2|log10|log1p|pow|fmod|remainder|floor|ceil|round|lround|llround|trunc|rint|lrint|nearbyint|fabs|copysign|frexp|ldexp|modf|scalbn|sincos|fma|fmin|fmax)[fl]?)$'
bad=$(printf '%s\n' "$syms" | grep -E "$forbidden" || true)
count=$(printf '%s\n' "$syms" | grep -c . || true)
if [ -n "$bad" ]; then
  echo "FAIL: $image has forbidden symbols:"
  printf '  %s\n' $bad
  exit 1
fi
echo "ok: $image: $count symbols, none from heap/exceptions/C++ runtime/stdio/libm"
