// libusb backend (hidapi-libusb). Paths are hidapi-libusb's "BUS-PORT[.PORT...]:CONFIG.INTERFACE", e.g. 1-4.2:1.0.
#ifndef QORIENT_PLATFORM_LIBUSB_HPP
#define QORIENT_PLATFORM_LIBUSB_HPP

#include <qorient/hid/hid.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace qorient {
namespace hid {
namespace libusb {

struct usb_path {
  std::uint8_t bus = 0;
  std::vector<std::uint8_t> ports;  // 1..7 port numbers
  std::uint8_t config = 0;
  std::uint8_t interface_number = 0;
};

[[nodiscard]] bool parse_path(const std::string& path, usb_path& out);

// wDescriptorLength of the report descriptor (type 0x22) in the HID class descriptor (type 0x21) found in an
// interface descriptor's extra bytes; 0 when absent or malformed.
[[nodiscard]] std::size_t report_descriptor_length(const std::uint8_t* extra, std::size_t n);

// The GET_DESCRIPTOR control transfer set-up: bmRequestType 0x81, bRequest 6, wValue 0x2200, wIndex interface.
struct control_setup {
  std::uint8_t request_type;
  std::uint8_t request;
  std::uint16_t value;
  std::uint16_t index;
  std::uint16_t length;
};
[[nodiscard]] control_setup report_descriptor_request(std::uint8_t interface_number, std::size_t length);

// Reads the descriptor with libusb (detaching the kernel driver for the transfer, reattached after).
[[nodiscard]] status read_descriptor(const std::string& path, std::vector<std::uint8_t>& out, std::string& error);

[[nodiscard]] std::vector<device_info> enumerate(std::uint16_t vid, std::uint16_t pid);
[[nodiscard]] open_result open(const std::string& path);

}  // namespace libusb
}  // namespace hid
}  // namespace qorient

#endif
