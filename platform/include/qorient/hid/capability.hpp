// The 2D-input capability of each top-level collection, and typed pointer events decoded through it.
// Freestanding: no heap, no exceptions, no libc. Header-only.
#ifndef QORIENT_HID_CAPABILITY_HPP
#define QORIENT_HID_CAPABILITY_HPP

#include <cstddef>
#include <cstdint>

#include <qorient/hid/descriptor.hpp>
#include <qorient/hid/report.hpp>

namespace qorient {
namespace hid {

// Usages used below (HID Usage Tables 1.3).
namespace usage {
constexpr std::uint16_t page_generic_desktop = 0x01;
constexpr std::uint16_t page_button = 0x09;
constexpr std::uint16_t page_consumer = 0x0C;
constexpr std::uint16_t page_digitizer = 0x0D;
constexpr std::uint32_t pointer = 0x00010001u, mouse = 0x00010002u, joystick = 0x00010004u, gamepad = 0x00010005u;
constexpr std::uint32_t x = 0x00010030u, y = 0x00010031u, z = 0x00010032u;
constexpr std::uint32_t rx = 0x00010033u, ry = 0x00010034u, rz = 0x00010035u;
constexpr std::uint32_t wheel = 0x00010038u, hat_switch = 0x00010039u;
constexpr std::uint32_t ac_pan = 0x000C0238u;
constexpr std::uint32_t tip_switch = 0x000D0042u, in_range = 0x000D0032u, contact_id = 0x000D0051u;
constexpr std::uint32_t tip_pressure = 0x000D0030u;
// qorient's orient-sensor (vendor page 0xFF51, see docs/hid.md): application 0x01, sequence 0x02, w x y z 0x03..6.
constexpr std::uint16_t page_qorient = 0xFF51;
constexpr std::uint32_t orient_sensor = 0xFF510001u, orient_sequence = 0xFF510002u, orient_w = 0xFF510003u;
}  // namespace usage

enum class device_kind : std::uint8_t { other, pointer, mouse, joystick, gamepad, digitizer, orientation };

constexpr const char* to_string(device_kind k) noexcept {
  switch (k) {
    case device_kind::other: return "other";
    case device_kind::pointer: return "pointer";
    case device_kind::mouse: return "mouse";
    case device_kind::joystick: return "joystick";
    case device_kind::gamepad: return "gamepad";
    case device_kind::digitizer: return "digitizer";
    case device_kind::orientation: return "orientation";
  }
  return "other";
}

constexpr int no_field = -1;
constexpr std::size_t max_buttons = 32;

// Field indices (into report_descriptor::fields) of one top-level collection's input, or no_field.
struct capability {
  std::uint16_t application;  // collection index
  std::uint32_t usage;        // the application collection's usage
  device_kind kind;
  bool relative;              // X/Y are Relative
  int x, y, wheel, pan, z, rx, ry, rz, hat, tip, in_range, pressure, contact;
  int buttons[max_buttons];   // buttons[i]: Button i+1 (Variable fields only)
  std::uint8_t button_count;  // highest button number present
  int quat[4];                // orientation: w x y z (q2_30)
  int sequence;
};

namespace detail {
constexpr void clear(capability& c) noexcept {
  c.application = no_collection;
  c.usage = 0;
  c.kind = device_kind::other;
  c.relative = false;
  c.x = c.y = c.wheel = c.pan = c.z = c.rx = c.ry = c.rz = c.hat = c.tip = c.in_range = c.pressure = c.contact =
      no_field;
  for (int& b : c.buttons) b = no_field;
  c.button_count = 0;
  for (int& q : c.quat) q = no_field;
  c.sequence = no_field;
}
}  // namespace detail

// Fills out[0..n) with the capability of every top-level collection that has X and Y input (any kind) or the
// orient-sensor quaternion, in collection order. Returns n (at most cap; more collections are not reported).
// The first matching input field wins for each role.
[[nodiscard]] inline std::size_t find_capabilities(const report_descriptor& d, capability* out,
                                                   std::size_t cap) noexcept {
  std::size_t n = 0;
  for (std::size_t ci = 0; ci < d.collection_count && n < cap; ++ci) {
    const collection& col = d.collections[ci];
    if (col.depth != 0) continue;
    capability c{};
    detail::clear(c);
    c.application = static_cast<std::uint16_t>(ci);
    c.usage = col.usage;
    for (std::size_t i = 0; i < d.field_count; ++i) {
      const field& f = d.fields[i];
      if (f.application != ci || f.type != report_type::input || (f.flags & flag_constant)) continue;
      const int idx = static_cast<int>(i);
      const bool var = (f.flags & flag_variable) != 0;
      auto take = [idx](int& slot) {
        if (slot == no_field) slot = idx;
      };
      if (!var) continue;
      switch (f.usage) {
        case usage::x: take(c.x); break;
        case usage::y: take(c.y); break;
        case usage::z: take(c.z); break;
        case usage::rx: take(c.rx); break;
        case usage::ry: take(c.ry); break;
        case usage::rz: take(c.rz); break;
        case usage::wheel: take(c.wheel); break;
        case usage::hat_switch: take(c.hat); break;
        case usage::ac_pan: take(c.pan); break;
        case usage::tip_switch: take(c.tip); break;
        case usage::in_range: take(c.in_range); break;
        case usage::tip_pressure: take(c.pressure); break;
        case usage::contact_id: take(c.contact); break;
        case usage::orient_sequence: take(c.sequence); break;
        default: break;
      }
      if (usage_page_of(f.usage) == usage::page_button) {
        const unsigned b = usage_id_of(f.usage);
        if (b >= 1 && b <= max_buttons) {
          take(c.buttons[b - 1]);
          if (b > c.button_count) c.button_count = static_cast<std::uint8_t>(b);
        }
      }
      if (f.usage >= usage::orient_w && f.usage < usage::orient_w + 4u) take(c.quat[f.usage - usage::orient_w]);
    }
    const bool has_xy = c.x != no_field && c.y != no_field;
    const bool has_quat = c.quat[0] != no_field && c.quat[1] != no_field && c.quat[2] != no_field &&
                          c.quat[3] != no_field;
    if (!has_xy && !has_quat) continue;
    if (has_xy) c.relative = (d.fields[c.x].flags & flag_relative) != 0;
    switch (col.usage) {
      case usage::mouse: c.kind = device_kind::mouse; break;
      case usage::pointer: c.kind = device_kind::pointer; break;
      case usage::joystick: c.kind = device_kind::joystick; break;
      case usage::gamepad: c.kind = device_kind::gamepad; break;
      case usage::orient_sensor: c.kind = device_kind::orientation; break;
      default:
        c.kind = usage_page_of(col.usage) == usage::page_digitizer ? device_kind::digitizer : device_kind::other;
        break;
    }
    out[n++] = c;
  }
  return n;
}

// One decoded report seen through a capability. `present` says which members this report carried.
enum event_part : std::uint16_t {
  part_xy = 1u << 0, part_buttons = 1u << 1, part_wheel = 1u << 2, part_pan = 1u << 3, part_z = 1u << 4,
  part_rxry = 1u << 5, part_rz = 1u << 6, part_hat = 1u << 7, part_tip = 1u << 8, part_in_range = 1u << 9,
  part_pressure = 1u << 10, part_quat = 1u << 11, part_sequence = 1u << 12,
};

struct pointer_event {
  std::uint16_t present;  // event_part bits
  bool relative;          // x, y are deltas (else absolute logical values, range in the X/Y fields)
  std::int64_t x, y, wheel, pan, z, rx, ry, rz, pressure;
  std::uint32_t buttons;  // bit i: Button i+1 pressed
  int hat;                // -1: centred (Null); else value - logical_min (0 = north, clockwise)
  bool tip, in_range;
  std::int32_t quat[4];   // orientation w x y z, q2_30
  std::int64_t sequence;
};

// Builds the event for a report already decoded into values (decode()). Returns false when that report carries
// none of the capability's fields.
[[nodiscard]] inline bool to_pointer_event(const report_descriptor& d, const capability& c, std::uint8_t report_id,
                                           const std::int64_t* values, pointer_event& e) noexcept {
  e = pointer_event{};
  e.hat = -1;
  e.relative = c.relative;
  auto in = [&](int idx) {
    return idx != no_field && static_cast<std::size_t>(idx) < d.field_count &&
           d.fields[idx].report_id == report_id;
  };
  auto mark = [&e](event_part p) { e.present = static_cast<std::uint16_t>(e.present | p); };
  if (in(c.x) && in(c.y)) {
    e.x = values[c.x];
    e.y = values[c.y];
    mark(part_xy);
  }
  for (std::size_t b = 0; b < max_buttons; ++b) {
    if (!in(c.buttons[b])) continue;
    if (values[c.buttons[b]] != 0) e.buttons |= 1u << b;
    mark(part_buttons);
  }
  if (in(c.wheel)) { e.wheel = values[c.wheel]; mark(part_wheel); }
  if (in(c.pan)) { e.pan = values[c.pan]; mark(part_pan); }
  if (in(c.z)) { e.z = values[c.z]; mark(part_z); }
  if (in(c.rx) && in(c.ry)) { e.rx = values[c.rx]; e.ry = values[c.ry]; mark(part_rxry); }
  if (in(c.rz)) { e.rz = values[c.rz]; mark(part_rz); }
  if (in(c.hat)) {
    const field& f = d.fields[c.hat];
    const std::int64_t v = values[c.hat];
    e.hat = (v < f.logical_min || v > f.logical_max) ? -1 : static_cast<int>(v - f.logical_min);
    mark(part_hat);
  }
  if (in(c.tip)) { e.tip = values[c.tip] != 0; mark(part_tip); }
  if (in(c.in_range)) { e.in_range = values[c.in_range] != 0; mark(part_in_range); }
  if (in(c.pressure)) { e.pressure = values[c.pressure]; mark(part_pressure); }
  if (in(c.quat[0]) && in(c.quat[1]) && in(c.quat[2]) && in(c.quat[3])) {
    for (int k = 0; k < 4; ++k) e.quat[k] = static_cast<std::int32_t>(values[c.quat[k]]);
    mark(part_quat);
  }
  if (in(c.sequence)) { e.sequence = values[c.sequence]; mark(part_sequence); }
  return e.present != 0;
}

}  // namespace hid
}  // namespace qorient

#endif
