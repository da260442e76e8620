// HID report-descriptor parser (HID 1.11 section 6.2.2) into a caller-provided, fixed-capacity table.
// Freestanding: no heap, no exceptions, no libc; usable on a microcontroller. Header-only.
//
// Semantics follow the Linux kernel's hid-core.c where the spec leaves room:
// - Logical/Physical Maximum are sign-extended only when the matching Minimum is < 0 (else read unsigned), so
//   `15 00 26 FF FF` is 0..65535 and `16 01 80 26 FF 7F` is -32767..32767.
// - Usages of 1 or 2 bytes take the Usage Page current at the main item (kernel's hid_concatenate_last_usage_page);
//   4-byte usages are extended (page in the high 16 bits).
// - Locals reset after every main item; Push/Pop save up to 4 global states.
// - Physical range 0..0 means "same as logical" (HID 1.11 6.2.2.7).
// Deviations, stated: a Constant item wider than 32 bits is accepted as padding (data items > 32 bits are errors);
// a report longer than max_report_bytes (4096, hidraw's limit) is an error.
#ifndef QORIENT_HID_DESCRIPTOR_HPP
#define QORIENT_HID_DESCRIPTOR_HPP

#include <cstddef>
#include <cstdint>

namespace qorient {
namespace hid {

enum class report_type : std::uint8_t { input = 0, output = 1, feature = 2 };

// Main-item data bits (HID 1.11 6.2.2.5), as stored in field::flags.
enum field_flag : std::uint16_t {
  flag_constant = 1u << 0,
  flag_variable = 1u << 1,  // clear: Array
  flag_relative = 1u << 2,  // clear: Absolute
  flag_wrap = 1u << 3,
  flag_nonlinear = 1u << 4,
  flag_no_preferred = 1u << 5,
  flag_null_state = 1u << 6,
  flag_volatile = 1u << 7,
  flag_buffered_bytes = 1u << 8,
};

enum class collection_type : std::uint8_t {
  physical = 0, application = 1, logical = 2, report = 3, named_array = 4, usage_switch = 5, usage_modifier = 6
};

constexpr std::uint16_t no_collection = 0xFFFFu;

// One value in a report. Data items give one field per value (count == 1); a Constant item gives one padding field
// with count == Report Count. Usages are 32-bit: page << 16 | id.
struct field {
  std::int64_t logical_min;
  std::int64_t logical_max;
  std::int64_t physical_min;
  std::int64_t physical_max;
  std::uint32_t usage;      // Variable: this value's usage. Array: usage of index logical_min.
  std::uint32_t usage_max;  // Array: usage of index logical_min + (usage_max - usage). Variable: == usage.
  std::uint32_t unit;       // raw Unit item (HID 1.11 6.2.2.7 nibble code)
  std::int8_t unit_exponent;
  std::uint8_t report_id;   // 0: the descriptor declares no Report ID
  report_type type;
  std::uint8_t bit_size;    // 1..32 for data fields (a Constant item wider than 255 bits per value stores 255)
  std::uint16_t bit_offset; // from the first data byte, i.e. after the report-ID byte when present
  std::uint16_t count;      // 1 for data fields
  std::uint16_t flags;      // field_flag bits
  std::uint16_t collection;   // innermost enclosing collection, or no_collection
  std::uint16_t application;  // top-level collection, or no_collection
};

struct collection {
  std::uint32_t usage;  // page << 16 | id; 0 when the Collection item had no usage
  collection_type type;
  std::uint8_t depth;   // 0 for top-level collections
  std::uint16_t parent; // index or no_collection
};

// Size of one report (per type and ID) in bits, excluding the report-ID byte.
struct report_info {
  std::uint8_t id;
  report_type type;
  std::uint16_t bits;
};

enum class parse_error : std::uint8_t {
  none = 0,
  truncated_item,        // item header says more bytes than remain
  too_many_fields,       // field table full: nothing is truncated silently
  too_many_collections,
  too_many_reports,
  too_many_usages,       // more than max_local_usages entries, or usage ranges spanning > max_usage_span
  usage_range,           // Usage Maximum without Minimum (or vice versa), max < min, or pages differ
  unbalanced_collection, // End Collection without Collection, or Collection left open at the end
  collection_too_deep,
  push_overflow,
  pop_without_push,
  bad_report_size,       // Report Size 0, or > 32 on a data item
  count_overflow,        // Report Count * Report Size beyond max_report_bytes
  bad_report_id,         // Report ID 0 or > 255
  mixed_report_ids,      // some main items with a Report ID, some without
  unknown_global,        // global item tag 0xC..0xF
  empty,                 // zero-length descriptor
};

// Not errors: things skipped, reported so a tool can say so.
enum parse_note : std::uint16_t {
  note_long_item = 1u << 0,         // long items (0xFE) are skipped
  note_reserved_item = 1u << 1,     // reserved item type 3
  note_unknown_main = 1u << 2,
  note_unknown_local = 1u << 3,     // includes Delimiter sets, which are not interpreted
  note_noncontiguous_array = 1u << 4,  // Array with listed usages that are not a contiguous range: min..max kept
  note_wide_constant = 1u << 5,     // Constant item with Report Size > 32
  note_reversed_range = 1u << 6,    // logical min > max after the sign rule; codec uses the bit-width range
};

struct parse_result {
  parse_error error;
  std::size_t offset;   // byte offset of the offending item (descriptor length for end-of-input errors)
  std::uint16_t notes;  // parse_note bits
  [[nodiscard]] constexpr bool ok() const noexcept { return error == parse_error::none; }
};

constexpr const char* to_string(parse_error e) noexcept {
  switch (e) {
    case parse_error::none: return "ok";
    case parse_error::truncated_item: return "truncated item";
    case parse_error::too_many_fields: return "too many fields for the field table";
    case parse_error::too_many_collections: return "too many collections for the table";
    case parse_error::too_many_reports: return "too many reports for the table";
    case parse_error::too_many_usages: return "too many usages in one main item";
    case parse_error::usage_range: return "bad usage range";
    case parse_error::unbalanced_collection: return "unbalanced collection";
    case parse_error::collection_too_deep: return "collections nested too deep";
    case parse_error::push_overflow: return "Push beyond the global stack";
    case parse_error::pop_without_push: return "Pop without Push";
    case parse_error::bad_report_size: return "report size 0 or > 32";
    case parse_error::count_overflow: return "report count overflow (report too long)";
    case parse_error::bad_report_id: return "report ID 0 or > 255";
    case parse_error::mixed_report_ids: return "main items both with and without report ID";
    case parse_error::unknown_global: return "unknown global item";
    case parse_error::empty: return "empty descriptor";
  }
  return "unknown error";
}

// A parsed descriptor: views into caller storage. Use descriptor_table<> for storage with the capacities inline.
struct report_descriptor {
  field* fields;
  std::size_t field_capacity;
  std::size_t field_count;
  collection* collections;
  std::size_t collection_capacity;
  std::size_t collection_count;
  report_info* reports;
  std::size_t report_capacity;
  std::size_t report_count;
  bool uses_report_ids;

  // Report size in bytes excluding the ID byte, or -1 when the descriptor has no such report.
  [[nodiscard]] constexpr long report_bytes(report_type t, std::uint8_t id) const noexcept {
    for (std::size_t i = 0; i < report_count; ++i) {
      if (reports[i].type == t && reports[i].id == id) return static_cast<long>((reports[i].bits + 7u) / 8u);
    }
    return -1;
  }
};

constexpr std::size_t max_report_bytes = 4096;
constexpr std::size_t max_local_usages = 32;        // Usage / Usage Min..Max entries per main item
constexpr std::uint32_t max_usage_span = 12288;     // the kernel's HID_MAX_USAGES
constexpr std::size_t max_collection_depth = 16;
constexpr std::size_t global_stack_depth = 4;

namespace detail {

struct global_state {
  std::uint32_t usage_page;
  std::int64_t logical_min, logical_max, physical_min, physical_max;
  std::uint32_t unit;
  std::int8_t unit_exponent;
  std::uint32_t report_size;
  std::uint32_t report_id;
  std::uint32_t report_count;
};

struct usage_entry {
  std::uint32_t first;  // full usage
  std::uint32_t last;   // == first for a single Usage
  std::uint8_t size;    // item size of first (for the page rule)
};

constexpr std::uint32_t udata(const std::uint8_t* p, std::size_t n) noexcept {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < n; ++i) v |= static_cast<std::uint32_t>(p[i]) << (8u * i);
  return v;
}

constexpr std::int64_t sdata(const std::uint8_t* p, std::size_t n) noexcept {
  const std::uint32_t v = udata(p, n);
  if (n == 0) return 0;
  const std::uint32_t sign = 1u << (8u * n - 1u);
  if (n < 4) return (v & sign) ? static_cast<std::int64_t>(v) - (static_cast<std::int64_t>(1) << (8u * n))
                               : static_cast<std::int64_t>(v);
  return static_cast<std::int64_t>(static_cast<std::int32_t>(v));
}

}  // namespace detail

// Parses `len` bytes into `out` (whose pointers and capacities the caller sets; counts are reset).
// Never reads past data[len-1], always terminates (every step consumes >= 1 byte), never asserts.
[[nodiscard]] inline parse_result parse(const std::uint8_t* data, std::size_t len, report_descriptor& out) noexcept {
  using detail::global_state;
  using detail::usage_entry;
  out.field_count = 0;
  out.collection_count = 0;
  out.report_count = 0;
  out.uses_report_ids = false;
  parse_result res{parse_error::none, 0, 0};
  auto fail = [&res](parse_error e, std::size_t at) {
    res.error = e;
    res.offset = at;
    return res;
  };
  if (data == nullptr || len == 0) return fail(parse_error::empty, 0);

  global_state g{};
  global_state stack[global_stack_depth]{};
  std::size_t sp = 0;
  usage_entry usages[max_local_usages]{};
  std::size_t n_usages = 0;
  std::uint32_t usage_span = 0;
  bool have_min = false;
  std::uint32_t pending_min = 0;
  std::uint8_t pending_min_size = 0;
  std::uint16_t open[max_collection_depth]{};
  std::size_t depth = 0;
  bool saw_unnumbered = false;

  auto reset_locals = [&]() {
    n_usages = 0;
    usage_span = 0;
    have_min = false;
  };
  // Kernel rule: usages of <= 2 bytes get the page in force when declared; at the main item, trailing ones whose
  // page differs from the last declared page are completed with it.
  auto complete = [&](std::uint32_t u, std::uint8_t size) -> std::uint32_t {
    return size <= 2 ? ((g.usage_page << 16) | (u & 0xFFFFu)) : u;
  };
  auto finalize_usages = [&]() {
    for (std::size_t k = n_usages; k-- > 0;) {
      usage_entry& e = usages[k];
      if (e.size > 2) continue;
      if ((e.first >> 16) == g.usage_page) break;
      e.first = (g.usage_page << 16) | (e.first & 0xFFFFu);
      e.last = (g.usage_page << 16) | (e.last & 0xFFFFu);
    }
  };
  auto usage_at = [&](std::uint32_t idx) -> std::uint32_t {  // idx-th usage of the flattened list; last repeats
    if (n_usages == 0) return 0;
    for (std::size_t k = 0; k < n_usages; ++k) {
      const std::uint32_t span = usages[k].last - usages[k].first + 1u;
      if (idx < span) return usages[k].first + idx;
      idx -= span;
    }
    return usages[n_usages - 1].last;
  };
  auto add_usage = [&](std::uint32_t first, std::uint32_t last, std::uint8_t size, std::size_t at) -> bool {
    if (n_usages >= max_local_usages || last - first + 1u > max_usage_span - usage_span) {
      fail(parse_error::too_many_usages, at);
      return false;
    }
    usages[n_usages++] = usage_entry{first, last, size};
    usage_span += last - first + 1u;
    return true;
  };

  std::size_t pos = 0;
  while (pos < len) {
    const std::size_t at = pos;
    const std::uint8_t prefix = data[pos];
    if (prefix == 0xFE) {  // long item: bDataSize, bLongItemTag, data
      if (len - pos < 3 || static_cast<std::size_t>(data[pos + 1]) > len - pos - 3)
        return fail(parse_error::truncated_item, at);
      pos += 3u + data[pos + 1];
      res.notes = static_cast<std::uint16_t>(res.notes | note_long_item);
      continue;
    }
    const std::size_t size = (prefix & 3u) == 3u ? 4u : (prefix & 3u);
    const unsigned type = (prefix >> 2) & 3u;
    const unsigned tag = prefix >> 4;
    if (size > len - pos - 1) return fail(parse_error::truncated_item, at);
    const std::uint8_t* d = data + pos + 1;
    pos += 1 + size;
    const std::uint32_t u = detail::udata(d, size);

    if (type == 0) {  // main
      if (tag == 0x8 || tag == 0x9 || tag == 0xB) {
        const report_type rt = tag == 0x8 ? report_type::input : (tag == 0x9 ? report_type::output
                                                                             : report_type::feature);
        if (have_min) return fail(parse_error::usage_range, at);
        const std::uint16_t flags = static_cast<std::uint16_t>(u & 0x1FFu);
        const bool constant = (flags & flag_constant) != 0;
        const std::uint32_t count = g.report_count;
        if (count > 0) {
          if (g.report_size == 0 || (!constant && g.report_size > 32))
            return fail(parse_error::bad_report_size, at);
          if (g.report_size > 32) res.notes = static_cast<std::uint16_t>(res.notes | note_wide_constant);
          if (g.report_id == 0) saw_unnumbered = true;
          if (saw_unnumbered && out.uses_report_ids) return fail(parse_error::mixed_report_ids, at);
          const std::uint8_t id = static_cast<std::uint8_t>(g.report_id);
          report_info* rep = nullptr;
          for (std::size_t k = 0; k < out.report_count; ++k)
            if (out.reports[k].id == id && out.reports[k].type == rt) rep = &out.reports[k];
          if (rep == nullptr) {
            if (out.report_count >= out.report_capacity) return fail(parse_error::too_many_reports, at);
            rep = &out.reports[out.report_count++];
            *rep = report_info{id, rt, 0};
          }
          const std::uint64_t bits = static_cast<std::uint64_t>(count) * g.report_size;
          if (bits > max_report_bytes * 8u - rep->bits) return fail(parse_error::count_overflow, at);
          const std::size_t needed = constant ? 1u : count;
          if (needed > out.field_capacity - out.field_count) return fail(parse_error::too_many_fields, at);
          finalize_usages();
          const std::uint16_t inner = depth ? open[depth - 1] : no_collection;
          const std::uint16_t app = depth ? open[0] : no_collection;
          const bool phys_unset = g.physical_min == 0 && g.physical_max == 0;
          const bool variable = (flags & flag_variable) != 0;
          if (!constant && !variable && n_usages > 1) {
            bool contiguous = true;
            for (std::size_t k = 1; k < n_usages; ++k)
              if (usages[k].first != usages[k - 1].last + 1u) contiguous = false;
            if (!contiguous) res.notes = static_cast<std::uint16_t>(res.notes | note_noncontiguous_array);
          }
          if (g.logical_min > g.logical_max) res.notes = static_cast<std::uint16_t>(res.notes | note_reversed_range);
          for (std::size_t k = 0; k < needed; ++k) {
            field& f = out.fields[out.field_count++];
            f.logical_min = g.logical_min;
            f.logical_max = g.logical_max;
            f.physical_min = phys_unset ? g.logical_min : g.physical_min;
            f.physical_max = phys_unset ? g.logical_max : g.physical_max;
            if (constant || variable) {
              f.usage = usage_at(static_cast<std::uint32_t>(k));
              f.usage_max = f.usage;
            } else {
              f.usage = usage_at(0);
              f.usage_max = n_usages ? usages[n_usages - 1].last : 0;
            }
            f.unit = g.unit;
            f.unit_exponent = g.unit_exponent;
            f.report_id = id;
            f.type = rt;
            f.bit_size = static_cast<std::uint8_t>(g.report_size > 255 ? 255 : g.report_size);
            f.bit_offset = static_cast<std::uint16_t>(rep->bits + k * g.report_size);
            f.count = static_cast<std::uint16_t>(constant ? count : 1u);
            f.flags = flags;
            f.collection = inner;
            f.application = app;
          }
          rep->bits = static_cast<std::uint16_t>(rep->bits + bits);
        }
        reset_locals();
      } else if (tag == 0xA) {  // Collection
        if (have_min) return fail(parse_error::usage_range, at);
        if (depth >= max_collection_depth) return fail(parse_error::collection_too_deep, at);
        if (out.collection_count >= out.collection_capacity) return fail(parse_error::too_many_collections, at);
        finalize_usages();
        const std::uint16_t idx = static_cast<std::uint16_t>(out.collection_count++);
        out.collections[idx] = collection{usage_at(0), static_cast<collection_type>(u & 0xFFu),
                                          static_cast<std::uint8_t>(depth),
                                          depth ? open[depth - 1] : no_collection};
        open[depth++] = idx;
        reset_locals();
      } else if (tag == 0xC) {  // End Collection
        if (depth == 0) return fail(parse_error::unbalanced_collection, at);
        --depth;
        reset_locals();
      } else {
        res.notes = static_cast<std::uint16_t>(res.notes | note_unknown_main);
        reset_locals();
      }
    } else if (type == 1) {  // global
      switch (tag) {
        case 0x0: g.usage_page = u & 0xFFFFu; break;
        case 0x1: g.logical_min = detail::sdata(d, size); break;
        case 0x2: g.logical_max = g.logical_min < 0 ? detail::sdata(d, size) : static_cast<std::int64_t>(u); break;
        case 0x3: g.physical_min = detail::sdata(d, size); break;
        case 0x4: g.physical_max = g.physical_min < 0 ? detail::sdata(d, size) : static_cast<std::int64_t>(u); break;
        case 0x5: {  // Unit Exponent: a 4-bit signed nibble; wider values are read signed (as the kernel does)
          const std::int64_t e = u <= 0xFu ? (u > 7u ? static_cast<std::int64_t>(u) - 16 : static_cast<std::int64_t>(u))
                                           : detail::sdata(d, size);
          g.unit_exponent = static_cast<std::int8_t>(e < -128 ? -128 : (e > 127 ? 127 : e));
          break;
        }
        case 0x6: g.unit = u; break;
        case 0x7: g.report_size = u; break;
        case 0x8:
          if (u == 0 || u > 255) return fail(parse_error::bad_report_id, at);
          if (saw_unnumbered) return fail(parse_error::mixed_report_ids, at);
          g.report_id = u;
          out.uses_report_ids = true;
          break;
        case 0x9: g.report_count = u; break;
        case 0xA:
          if (sp >= global_stack_depth) return fail(parse_error::push_overflow, at);
          stack[sp++] = g;
          break;
        case 0xB:
          if (sp == 0) return fail(parse_error::pop_without_push, at);
          g = stack[--sp];
          break;
        default: return fail(parse_error::unknown_global, at);
      }
    } else if (type == 2) {  // local
      switch (tag) {
        case 0x0:
          if (!add_usage(complete(u, static_cast<std::uint8_t>(size)), complete(u, static_cast<std::uint8_t>(size)),
                         static_cast<std::uint8_t>(size), at))
            return res;
          break;
        case 0x1:
          if (have_min) return fail(parse_error::usage_range, at);
          have_min = true;
          pending_min = complete(u, static_cast<std::uint8_t>(size));
          pending_min_size = static_cast<std::uint8_t>(size);
          break;
        case 0x2: {
          if (!have_min) return fail(parse_error::usage_range, at);
          const std::uint32_t mx = size <= 2 ? ((pending_min & 0xFFFF0000u) | (u & 0xFFFFu)) : u;
          if (mx < pending_min || (mx >> 16) != (pending_min >> 16)) return fail(parse_error::usage_range, at);
          have_min = false;
          if (!add_usage(pending_min, mx, pending_min_size, at)) return res;
          break;
        }
        case 0x3: case 0x4: case 0x5: case 0x7: case 0x8: case 0x9: break;  // designators, strings: not used
        default: res.notes = static_cast<std::uint16_t>(res.notes | note_unknown_local); break;
      }
    } else {
      res.notes = static_cast<std::uint16_t>(res.notes | note_reserved_item);
    }
  }
  if (depth != 0) return fail(parse_error::unbalanced_collection, len);
  if (have_min) return fail(parse_error::usage_range, len);
  res.offset = len;
  return res;
}

// Storage with inline capacities, e.g. `descriptor_table<128> t; auto r = t.parse(bytes, n);`.
template <std::size_t MaxFields, std::size_t MaxCollections = 32, std::size_t MaxReports = 32>
struct descriptor_table {
  field fields[MaxFields];
  collection collections[MaxCollections];
  report_info reports[MaxReports];
  report_descriptor desc{fields, MaxFields, 0, collections, MaxCollections, 0, reports, MaxReports, 0, false};

  [[nodiscard]] parse_result parse(const std::uint8_t* data, std::size_t len) noexcept {
    return hid::parse(data, len, desc);
  }
};

// Usage helpers.
constexpr std::uint16_t usage_page_of(std::uint32_t usage) noexcept { return static_cast<std::uint16_t>(usage >> 16); }
constexpr std::uint16_t usage_id_of(std::uint32_t usage) noexcept { return static_cast<std::uint16_t>(usage & 0xFFFFu); }
constexpr std::uint32_t make_usage(std::uint16_t page, std::uint16_t id) noexcept {
  return (static_cast<std::uint32_t>(page) << 16) | id;
}

}  // namespace hid
}  // namespace qorient

#endif
