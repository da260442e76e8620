// qorient::hid::open / enumerate: device strings to the sim, replay, or the compiled real backend.
#include <qorient/hid/hid.hpp>
#include <qorient/hid/recording.hpp>
#include <qorient/hid/sim.hpp>

#if defined(QORIENT_HID_NO_REAL_BACKEND)
namespace real {
inline std::vector<qorient::hid::device_info> enumerate(std::uint16_t, std::uint16_t) { return {}; }
inline qorient::hid::open_result open(const std::string& path) {
  qorient::hid::open_result r;
  r.st = qorient::hid::status::unsupported;
  r.error = "no real HID backend compiled in (hidapi not found at build time): " + path;
  return r;
}
}  // namespace real
#define QORIENT_HID_REAL_NAME "none"
#elif defined(QORIENT_HID_USE_LIBUSB)
#include "../libusb/libusb.hpp"
namespace real = qorient::hid::libusb;
#define QORIENT_HID_REAL_NAME "libusb"
#else
#include "../hidraw/hidraw.hpp"
namespace real = qorient::hid::hidraw;
#define QORIENT_HID_REAL_NAME "hidraw"
#endif

namespace qorient {
namespace hid {

const char* backend_name() noexcept { return QORIENT_HID_REAL_NAME; }

open_result open(std::string_view text) {
  const spec_result s = parse_device_spec(text);
  if (s.st != status::ok) {
    open_result r;
    r.st = s.st;
    r.error = s.error;
    return r;
  }
  switch (s.spec.type) {
    case device_spec::kind::sim: return sim::open(s.spec.profile, s.spec.script);
    case device_spec::kind::recording: {
      recording rec;
      const recording_result lr = load_recording(s.spec.path, rec);
      if (lr.st != status::ok) {
        open_result r;
        r.st = lr.st;
        r.error = s.spec.path + ": " + lr.error;
        return r;
      }
      if (rec.name.empty()) rec.name = s.spec.path;
      return sim::open_replay(rec);
    }
    case device_spec::kind::vid_pid: {
      const std::vector<device_info> list = real::enumerate(s.spec.vendor_id, s.spec.product_id);
      if (s.spec.index >= list.size()) {
        open_result r;
        r.st = status::not_found;
        r.error = "no device " + std::string(text) + " (" + std::to_string(list.size()) + " match)";
        return r;
      }
      return real::open(list[s.spec.index].path);
    }
    case device_spec::kind::path: break;
  }
  return real::open(s.spec.path);
}

std::vector<device_info> enumerate(std::uint16_t vendor_id, std::uint16_t product_id, bool include_sim) {
  std::vector<device_info> out = real::enumerate(vendor_id, product_id);
  if (include_sim) {
    for (device_info& d : sim::enumerate()) {
      if ((vendor_id == 0 || d.vendor_id == vendor_id) && (product_id == 0 || d.product_id == product_id))
        out.push_back(std::move(d));
    }
  }
  return out;
}

}  // namespace hid
}  // namespace qorient
