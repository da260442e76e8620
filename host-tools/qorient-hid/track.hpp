// qorient-hid track, record and replay.
#ifndef QORIENT_HID_TOOL_TRACK_HPP
#define QORIENT_HID_TOOL_TRACK_HPP

#include "cli.hpp"

namespace qorient_hid {

int run_track(const cli& c, const stop_flag& stop);
int run_record(const cli& c, const stop_flag& stop);
int run_replay(const cli& c, const stop_flag& stop);

}  // namespace qorient_hid

#endif
