// One fuzz input through parser + decoder + encoder + capabilities. Input layout:
//   byte 0..1   descriptor length L (little-endian, taken modulo the bytes left)
//   L bytes     report descriptor
//   then        reports, each as one length byte N followed by N bytes (a short last one is used as is)
// Returns false when an invariant breaks (the fuzzer then aborts; the corpus test fails). Invariants: the
// parser's offset lies within the input; every field fits its report; re-encoding decoded values and decoding
// again gives the values insert() says it wrote.
#ifndef QORIENT_TESTS_PLATFORM_FUZZ_ONE_HPP
#define QORIENT_TESTS_PLATFORM_FUZZ_ONE_HPP

#include <qorient/hid/capability.hpp>
#include <qorient/hid/descriptor.hpp>
#include <qorient/hid/report.hpp>

#include <cstddef>
#include <cstdint>
#include <memory>

namespace qorient_test {

inline bool fuzz_one(const std::uint8_t* data, std::size_t size) {
  using namespace qorient::hid;
  if (size < 2) return true;
  std::size_t len = static_cast<std::size_t>(data[0] | (data[1] << 8));
  data += 2;
  size -= 2;
  len = size == 0 ? 0 : len % (size + 1);
  auto table = std::make_unique<descriptor_table<256, 32, 32>>();
  const parse_result pr = table->parse(data, len);
  if (pr.offset > len) return false;
  const report_descriptor& d = table->desc;
  if (d.field_count > 256 || d.collection_count > 32 || d.report_count > 32) return false;
  for (std::size_t i = 0; i < d.field_count; ++i) {
    const field& f = d.fields[i];
    const long bytes = d.report_bytes(f.type, f.report_id);
    if (bytes < 0) return false;
    if ((f.flags & flag_constant) == 0 &&
        (f.bit_size == 0 || f.bit_size > 32 || f.bit_offset + f.bit_size > static_cast<unsigned long>(bytes) * 8u))
      return false;
  }
  capability caps[8];
  const std::size_t ncap = find_capabilities(d, caps, 8);
  auto values = std::make_unique<std::int64_t[]>(256);
  auto again = std::make_unique<std::int64_t[]>(256);
  std::uint8_t out[max_report_bytes + 1];
  std::size_t pos = len;
  while (pos < size) {
    std::size_t n = data[pos++];
    if (n > size - pos) n = size - pos;
    const std::uint8_t* rep = data + pos;
    pos += n;
    for (int t = 0; t < 3; ++t) {
      const auto type = static_cast<report_type>(t);
      for (std::size_t i = 0; i < 256; ++i) values[i] = 0;
      const codec_result r = decode(d, type, rep, n, values.get(), 256);
      if (!r.ok()) continue;
      if (r.size != n) return false;
      for (std::size_t c = 0; c < ncap; ++c) {
        pointer_event e{};
        (void)to_pointer_event(d, caps[c], r.report_id, values.get(), e);
      }
      const codec_result w = encode(d, type, r.report_id, values.get(), 256, out, sizeof out);
      if (!w.ok() || w.size != n) return false;
      for (std::size_t i = 0; i < 256; ++i) again[i] = 0;
      if (!decode(d, type, out, w.size, again.get(), 256).ok()) return false;
      for (std::size_t i = 0; i < d.field_count; ++i) {
        const field& f = d.fields[i];
        if (f.type != type || f.report_id != r.report_id || (f.flags & flag_constant)) continue;
        std::uint8_t scratch[8] = {};
        field g = f;
        g.bit_offset = 0;
        std::int64_t written = 0;
        (void)insert(g, scratch, sizeof scratch, values[i], &written);
        if (again[i] != written) return false;
      }
    }
  }
  return true;
}

}  // namespace qorient_test

#endif
