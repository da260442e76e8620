// hidraw backend (hidapi-hidraw). Paths are /dev/hidrawN.
#ifndef QORIENT_PLATFORM_HIDRAW_HPP
#define QORIENT_PLATFORM_HIDRAW_HPP

#include <qorient/hid/hid.hpp>

#include <string>
#include <vector>

namespace qorient {
namespace hid {
namespace hidraw {

[[nodiscard]] std::vector<device_info> enumerate(std::uint16_t vid, std::uint16_t pid);
[[nodiscard]] open_result open(const std::string& path);

// Reads <sysfs_root>/class/hidraw/<hidrawN>/device/report_descriptor for dev_path /dev/hidrawN (or hidrawN).
// not_found when the file is missing, bad_data when empty or dev_path is not a hidraw node.
[[nodiscard]] status read_sysfs_descriptor(const std::string& sysfs_root, const std::string& dev_path,
                                           std::vector<std::uint8_t>& out, std::string& error);

// HIDIOCGRDESCSIZE + HIDIOCGRDESC on dev_path (needs read access to the node).
[[nodiscard]] status read_ioctl_descriptor(const std::string& dev_path, std::vector<std::uint8_t>& out,
                                           std::string& error);

}  // namespace hidraw
}  // namespace hid
}  // namespace qorient

#endif
