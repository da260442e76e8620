// qorient-hid list and describe.
#ifndef QORIENT_HID_TOOL_DESCRIBE_HPP
#define QORIENT_HID_TOOL_DESCRIBE_HPP

#include "cli.hpp"

namespace qorient_hid {

int run_list(const cli& c);
int run_describe(const cli& c);

}  // namespace qorient_hid

#endif
