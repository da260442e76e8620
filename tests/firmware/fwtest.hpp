// A tiny test runner for firmware images (GoogleTest does not fit a 16 KiB-RAM target): checks count passes and
// failures, failures print their line, and the run ends with "N passed, N failed" and a non-zero exit on failure.
// The same source builds on the host (stdio) and on the targets (semihosting).
#ifndef QORIENT_FWTEST_HPP
#define QORIENT_FWTEST_HPP

#include <cstdint>

#if defined(QORIENT_FW_TARGET)
#include "semihosting.h"
inline void fw_puts(const char* s) { qorient_semihost_write0(s); }
#else
#include <cstdio>
inline void fw_puts(const char* s) { std::fputs(s, stdout); }
#endif

namespace fwtest {

inline unsigned g_passed = 0;
inline unsigned g_failed = 0;

inline void put_u64(std::uint64_t v) {
  char buf[24];
  int i = 23;
  buf[i] = 0;
  do {
    buf[--i] = static_cast<char>('0' + v % 10);
    v /= 10;
  } while (v != 0);
  fw_puts(buf + i);
}

inline void put_hex(std::uint64_t v) {
  char buf[19];
  buf[0] = '0';
  buf[1] = 'x';
  for (int i = 0; i < 16; ++i) buf[2 + i] = "0123456789abcdef"[(v >> (60 - 4 * i)) & 0xf];
  buf[18] = 0;
  fw_puts(buf);
}

inline void check(bool ok, const char* what, int line) {
  if (ok) {
    ++g_passed;
    return;
  }
  ++g_failed;
  fw_puts("FAIL line ");
  put_u64(static_cast<std::uint64_t>(line));
  fw_puts(": ");
  fw_puts(what);
  fw_puts("\n");
}

inline int finish() {
  put_u64(g_passed);
  fw_puts(" passed, ");
  put_u64(g_failed);
  fw_puts(" failed\n");
  return g_failed == 0 ? 0 : 1;
}

// FNV-1a over 64-bit words: a digest of a long sequence of results, compared against the host's.
struct digest {
  std::uint64_t h = 0xcbf29ce484222325ull;
  void add(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) {
      h ^= (v >> (8 * i)) & 0xff;
      h *= 0x100000001b3ull;
    }
  }
};

}  // namespace fwtest

#define FW_CHECK(cond) ::fwtest::check((cond), #cond, __LINE__)

#endif
