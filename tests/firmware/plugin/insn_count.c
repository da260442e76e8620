/* qorient's instruction counter for firmware images under qemu-system-arm:
 *   -plugin insn_count.so,begin=0xADDR,end=0xADDR
 * counts the guest instructions executed from each execution of the instruction at `begin` (a marker function)
 * until the next one at `end`, and prints one line per segment, "segment N: COUNT", in order. Deterministic: TCG
 * executes the same instructions for the same image and input. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "qemu_plugin_api.h"

QORIENT_PLUGIN_EXPORT int qemu_plugin_version = 1;

static uint64_t g_begin, g_end;
static uint64_t g_count;
static int g_active;
static unsigned g_segment;

static void on_insn(unsigned int vcpu, void *userdata) {
  const uint64_t pc = (uint64_t)(uintptr_t)userdata;
  (void)vcpu;
  if (pc == g_begin) {
    g_active = 1;
    g_count = 0;
    return;
  }
  if (pc == g_end && g_active) {
    char line[64];
    g_active = 0;
    snprintf(line, sizeof line, "segment %u: %llu\n", ++g_segment, (unsigned long long)g_count);
    qemu_plugin_outs(line);
    return;
  }
  if (g_active) ++g_count;
}

static void on_tb(qemu_plugin_id_t id, struct qemu_plugin_tb *tb) {
  size_t i, n = qemu_plugin_tb_n_insns(tb);
  (void)id;
  for (i = 0; i < n; ++i) {
    struct qemu_plugin_insn *insn = qemu_plugin_tb_get_insn(tb, i);
    qemu_plugin_register_vcpu_insn_exec_cb(insn, on_insn, QEMU_PLUGIN_CB_NO_REGS,
                                           (void *)(uintptr_t)qemu_plugin_insn_vaddr(insn));
  }
}

QORIENT_PLUGIN_EXPORT int qemu_plugin_install(qemu_plugin_id_t id, const struct qemu_info_t *info, int argc,
                                              char **argv);
QORIENT_PLUGIN_EXPORT int qemu_plugin_install(qemu_plugin_id_t id, const struct qemu_info_t *info, int argc,
                                              char **argv) {
  int i;
  (void)info;
  for (i = 0; i < argc; ++i) {
    if (strncmp(argv[i], "begin=", 6) == 0) g_begin = strtoull(argv[i] + 6, NULL, 0) & ~1ull;
    if (strncmp(argv[i], "end=", 4) == 0) g_end = strtoull(argv[i] + 4, NULL, 0) & ~1ull;
  }
  if (g_begin == 0 || g_end == 0) {
    fprintf(stderr, "insn_count: usage: -plugin insn_count.so,begin=ADDR,end=ADDR\n");
    return -1;
  }
  qemu_plugin_register_vcpu_tb_trans_cb(id, on_tb);
  return 0;
}
