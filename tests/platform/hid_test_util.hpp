// Helpers shared by the platform tests.
#ifndef QORIENT_TESTS_PLATFORM_HID_TEST_UTIL_HPP
#define QORIENT_TESTS_PLATFORM_HID_TEST_UTIL_HPP

#include <qorient/hid/descriptor.hpp>
#include <qorient/hid/sim.hpp>

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

namespace qorient_test {

inline std::vector<std::uint8_t> profile_bytes(const char* name) {
  const qorient::hid::sim::profile* p = qorient::hid::sim::find_profile(name);
  if (p == nullptr) return {};
  return std::vector<std::uint8_t>(p->descriptor, p->descriptor + p->descriptor_size);
}

// A parsed descriptor with generous capacities, on the heap.
struct parsed {
  std::unique_ptr<qorient::hid::descriptor_table<512, 64, 64>> t =
      std::make_unique<qorient::hid::descriptor_table<512, 64, 64>>();
  qorient::hid::parse_result result{};
  std::vector<std::uint8_t> bytes;
  const qorient::hid::report_descriptor& d() const { return t->desc; }
};

inline parsed parse_bytes(std::vector<std::uint8_t> bytes) {
  parsed p;
  p.bytes = std::move(bytes);
  p.result = p.t->parse(p.bytes.data(), p.bytes.size());
  return p;
}

inline std::vector<std::uint8_t> hex(const std::string& s) {
  std::vector<std::uint8_t> out;
  std::size_t i = 0;
  while (i < s.size()) {
    if (s[i] == ' ' || s[i] == '\n' || s[i] == '\r' || s[i] == '\t') {
      ++i;
      continue;
    }
    out.push_back(static_cast<std::uint8_t>(std::stoul(s.substr(i, 2), nullptr, 16)));
    i += 2;
  }
  return out;
}

}  // namespace qorient_test

#endif
