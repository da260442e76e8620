// HID report codec: one field layout (descriptor.hpp) drives both decode (bytes -> values) and encode
// (values -> bytes). Freestanding: no heap, no exceptions, no libc. Header-only.
//
// Wire format: when the descriptor declares any Report ID the first byte is the ID (as hidapi's hid_read and
// Linux hidraw deliver it), else the report starts with data. Bits are little-endian, LSB first (HID 1.11 5.8).
// A value is sign-extended iff its field's logical minimum is < 0 (the kernel's rule, mirroring the parser's).
#ifndef QORIENT_HID_REPORT_HPP
#define QORIENT_HID_REPORT_HPP

#include <cstddef>
#include <cstdint>

#include <qorient/hid/descriptor.hpp>

namespace qorient {
namespace hid {

enum class codec_error : std::uint8_t {
  none = 0,
  empty,              // zero-length report
  short_report,       // fewer bytes than the descriptor's report size
  long_report,        // more bytes than the descriptor's report size
  unknown_report_id,  // no report of this type and ID in the descriptor (with no IDs: no report of this type)
  buffer_too_small,   // encode output or decode value array smaller than needed
};

constexpr const char* to_string(codec_error e) noexcept {
  switch (e) {
    case codec_error::none: return "ok";
    case codec_error::empty: return "empty report";
    case codec_error::short_report: return "report shorter than the descriptor says";
    case codec_error::long_report: return "report longer than the descriptor says";
    case codec_error::unknown_report_id: return "unknown report ID";
    case codec_error::buffer_too_small: return "buffer too small";
  }
  return "unknown error";
}

struct codec_result {
  codec_error error;
  std::uint8_t report_id;
  std::size_t size;  // encode: bytes written (with the ID byte); decode: bytes consumed
  [[nodiscard]] constexpr bool ok() const noexcept { return error == codec_error::none; }
};

struct value_range {
  std::int64_t lo;
  std::int64_t hi;
};

// What a field can carry: the logical range intersected with what bit_size bits hold (signed when
// logical_min < 0). A reversed logical range (min > max), or one the bits cannot hold at all (e.g. -32767..-213
// in 1 bit), falls back to the bit-width range.
[[nodiscard]] constexpr value_range bit_range(const field& f) noexcept {
  const unsigned n = f.bit_size > 32 ? 32u : (f.bit_size == 0 ? 1u : f.bit_size);
  if (f.logical_min < 0) {
    return value_range{-(static_cast<std::int64_t>(1) << (n - 1)), (static_cast<std::int64_t>(1) << (n - 1)) - 1};
  }
  return value_range{0, (static_cast<std::int64_t>(1) << n) - 1};
}

[[nodiscard]] constexpr value_range effective_range(const field& f) noexcept {
  const value_range b = bit_range(f);
  if (f.logical_min > f.logical_max) return b;
  const value_range e{f.logical_min > b.lo ? f.logical_min : b.lo, f.logical_max < b.hi ? f.logical_max : b.hi};
  return e.lo > e.hi ? b : e;
}

// True when v is a Null-state value (outside the logical range of a field with flag_null_state), or an Array
// value that selects no usage.
[[nodiscard]] constexpr bool is_null(const field& f, std::int64_t v) noexcept {
  if ((f.flags & (flag_null_state)) == 0 && (f.flags & flag_variable) != 0) return false;
  return v < f.logical_min || v > f.logical_max;
}

namespace detail {

// Reads bit_size (1..32) bits at bit offset `off` of p[0..n). Returns false (value untouched) if out of bounds.
constexpr bool get_bits(const std::uint8_t* p, std::size_t n, std::size_t off, unsigned size,
                        std::uint32_t& out) noexcept {
  if (size == 0 || size > 32) return false;
  const std::size_t first = off / 8u;
  const std::size_t last = (off + size - 1u) / 8u;
  if (last >= n) return false;
  std::uint64_t acc = 0;
  for (std::size_t i = first; i <= last; ++i) acc |= static_cast<std::uint64_t>(p[i]) << (8u * (i - first));
  acc >>= off % 8u;
  out = static_cast<std::uint32_t>(acc & ((static_cast<std::uint64_t>(1) << size) - 1u));
  return true;
}

constexpr bool put_bits(std::uint8_t* p, std::size_t n, std::size_t off, unsigned size, std::uint32_t v) noexcept {
  if (size == 0 || size > 32) return false;
  const std::size_t last = (off + size - 1u) / 8u;
  if (last >= n) return false;
  for (unsigned b = 0; b < size; ++b) {
    const std::size_t bit = off + b;
    const std::uint8_t mask = static_cast<std::uint8_t>(1u << (bit % 8u));
    if ((v >> b) & 1u) {
      p[bit / 8u] = static_cast<std::uint8_t>(p[bit / 8u] | mask);
    } else {
      p[bit / 8u] = static_cast<std::uint8_t>(p[bit / 8u] & static_cast<std::uint8_t>(~mask));
    }
  }
  return true;
}

constexpr const report_info* find_report(const report_descriptor& d, report_type t, std::uint8_t id) noexcept {
  for (std::size_t i = 0; i < d.report_count; ++i)
    if (d.reports[i].type == t && d.reports[i].id == id) return &d.reports[i];
  return nullptr;
}

}  // namespace detail

// Raw bits of field f -> value, sign-extended iff logical_min < 0. `payload` excludes the report-ID byte.
[[nodiscard]] constexpr bool extract(const field& f, const std::uint8_t* payload, std::size_t n,
                                     std::int64_t& value) noexcept {
  std::uint32_t raw = 0;
  if (!detail::get_bits(payload, n, f.bit_offset, f.bit_size, raw)) return false;
  if (f.logical_min < 0 && f.bit_size < 32 && (raw >> (f.bit_size - 1u)) & 1u) {
    value = static_cast<std::int64_t>(raw) - (static_cast<std::int64_t>(1) << f.bit_size);
  } else if (f.logical_min < 0 && f.bit_size == 32) {
    value = static_cast<std::int64_t>(static_cast<std::int32_t>(raw));
  } else {
    value = static_cast<std::int64_t>(raw);
  }
  return true;
}

// Clamps v to effective_range(f) (Null-state fields: a value outside the logical range but inside the bit range is
// kept, it is the Null value) and writes it. Returns the value actually written through `written`.
constexpr bool insert(const field& f, std::uint8_t* payload, std::size_t n, std::int64_t v,
                      std::int64_t* written = nullptr) noexcept {
  const value_range b = bit_range(f);
  const value_range e = effective_range(f);
  const bool keep_null = (f.flags & flag_null_state) != 0 && (v < f.logical_min || v > f.logical_max);
  const value_range r = keep_null ? b : e;
  if (v < r.lo) v = r.lo;
  if (v > r.hi) v = r.hi;
  if (written != nullptr) *written = v;
  return detail::put_bits(payload, n, f.bit_offset, f.bit_size,
                          static_cast<std::uint32_t>(static_cast<std::uint64_t>(v) & 0xFFFFFFFFu));
}

// Decodes one report of type t. values[i] receives field i for every data field of that report (others are left
// as they are); values_capacity must be >= d.field_count.
[[nodiscard]] inline codec_result decode(const report_descriptor& d, report_type t, const std::uint8_t* report,
                                         std::size_t len, std::int64_t* values,
                                         std::size_t values_capacity) noexcept {
  codec_result r{codec_error::none, 0, 0};
  if (report == nullptr || len == 0) {
    r.error = codec_error::empty;
    return r;
  }
  if (values == nullptr || values_capacity < d.field_count) {
    r.error = codec_error::buffer_too_small;
    return r;
  }
  const std::size_t skip = d.uses_report_ids ? 1u : 0u;
  r.report_id = d.uses_report_ids ? report[0] : 0;
  const report_info* info = detail::find_report(d, t, r.report_id);
  if (info == nullptr) {
    r.error = codec_error::unknown_report_id;
    return r;
  }
  const std::size_t need = (info->bits + 7u) / 8u;
  if (len - skip < need) {
    r.error = codec_error::short_report;
    return r;
  }
  if (len - skip > need) {
    r.error = codec_error::long_report;
    return r;
  }
  const std::uint8_t* payload = report + skip;
  for (std::size_t i = 0; i < d.field_count; ++i) {
    const field& f = d.fields[i];
    if (f.type != t || f.report_id != r.report_id) continue;
    if (f.flags & flag_constant) {
      values[i] = 0;
      continue;
    }
    std::int64_t v = 0;
    if (extract(f, payload, need, v)) values[i] = v;
  }
  r.size = len;
  return r;
}

// Encodes report (t, id) from values (indexed like d.fields, clamped as insert() does); constant fields are 0.
// Writes the ID byte first when the descriptor uses IDs (id must then be non-zero).
[[nodiscard]] inline codec_result encode(const report_descriptor& d, report_type t, std::uint8_t id,
                                         const std::int64_t* values, std::size_t n_values, std::uint8_t* out,
                                         std::size_t capacity) noexcept {
  codec_result r{codec_error::none, id, 0};
  const report_info* info = detail::find_report(d, t, id);
  if (info == nullptr || (d.uses_report_ids && id == 0)) {
    r.error = codec_error::unknown_report_id;
    return r;
  }
  const std::size_t skip = d.uses_report_ids ? 1u : 0u;
  const std::size_t need = (info->bits + 7u) / 8u;
  if (out == nullptr || capacity < need + skip || values == nullptr || n_values < d.field_count) {
    r.error = codec_error::buffer_too_small;
    return r;
  }
  for (std::size_t i = 0; i < need + skip; ++i) out[i] = 0;
  if (skip) out[0] = id;
  std::uint8_t* payload = out + skip;
  for (std::size_t i = 0; i < d.field_count; ++i) {
    const field& f = d.fields[i];
    if (f.type != t || f.report_id != id || (f.flags & flag_constant)) continue;
    (void)insert(f, payload, need, values[i]);
  }
  r.size = need + skip;
  return r;
}

}  // namespace hid
}  // namespace qorient

#endif
