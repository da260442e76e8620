// Recordings in hid-recorder's text format (hid-tools), written from any transport and replayed by the simulator
// (sim::open_replay, or the device string rec:FILE):
//   # comment
//   R: <size> <descriptor bytes, hex>
//   N: <name>
//   I: <bus, hex> <vendor, 4 hex> <product, 4 hex>
//   E: <seconds>.<microseconds, 6 digits> <size> <report bytes, hex>
// The reader also accepts the D:/P: lines hid-recorder writes (ignored). Times are from the first report of the
// recording's clock (the simulator's virtual clock, or the steady clock for real devices).
#ifndef QORIENT_HID_RECORDING_HPP
#define QORIENT_HID_RECORDING_HPP

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <qorient/hid/hid.hpp>

namespace qorient {
namespace hid {

struct recording {
  std::string name;
  std::uint16_t bus_type = bus::unknown;
  std::uint16_t vendor_id = 0;
  std::uint16_t product_id = 0;
  std::vector<std::uint8_t> descriptor;
  struct event {
    std::uint64_t time_us;
    std::vector<std::uint8_t> data;
  };
  std::vector<event> events;
};

struct recording_result {
  status st = status::ok;
  std::size_t line = 0;  // 1-based line of the error
  std::string error;
};

[[nodiscard]] std::string format_recording(const recording& r);
[[nodiscard]] std::string format_event(std::uint64_t time_us, const std::uint8_t* data, std::size_t n);
[[nodiscard]] recording_result parse_recording(std::string_view text, recording& out);
[[nodiscard]] recording_result load_recording(const std::string& path, recording& out);
[[nodiscard]] status save_recording(const std::string& path, const recording& r, std::string* error = nullptr);

// Reads reports from dev until max_reports are recorded, the device's clock has run duration_us since the call,
// a read times out after idle_timeout_ms, or a read fails (dev.last_status() tells). The first report is at t=0.
[[nodiscard]] recording record(device& dev, std::size_t max_reports, std::uint64_t duration_us, int idle_timeout_ms);

}  // namespace hid
}  // namespace qorient

#endif
