#include <qorient/math.hpp>

int main() {
  const qorient::q2_30 half(0.5);
  return qorient::sqrt(half * half) == half ? 0 : 1;
}
