// Instructions per call on the firmware targets: each entry runs one call between two marker functions, and the
// QEMU plugin (plugin/insn_count.c) counts the instructions of each segment. The image first prints the entry
// names in order; count-insns.sh pairs them with the plugin's segments and subtracts the empty entry's count
// (call, marker and volatile load/store overhead). Inputs come from volatile storage so nothing folds away.
#include <qorient/math.hpp>

#include "cost_entries.hpp"
#include "fwtest.hpp"

extern "C" {
__attribute__((noinline, noipa)) void qorient_mark_begin(void) { __asm volatile("nop"); }
__attribute__((noinline, noipa)) void qorient_mark_end(void) { __asm volatile("nop\n\tnop"); }
}

int main() {
  const cost::entry* e = cost::entries();
  const unsigned n = cost::entry_count();
  for (unsigned i = 0; i < n; ++i) {
    fw_puts("entry ");
    fw_puts(e[i].name);
    fw_puts("\n");
  }
  for (unsigned i = 0; i < n; ++i) {
    qorient_mark_begin();
    e[i].run();
    qorient_mark_end();
  }
  return 0;
}
