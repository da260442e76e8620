// qorient-hid: list / describe HID devices with 2D input, and turn their input into a stream of arcball
// orientation updates (track), record and replay hid-recorder files. See docs/qorient-hid.md.
#include <csignal>
#include <cstring>

#include "cli.hpp"
#include "describe.hpp"
#include "track.hpp"

using namespace qorient_hid;

namespace {

volatile std::sig_atomic_t g_stop = 0;

extern "C" void on_signal(int) { g_stop = 1; }

void install_signals() {
  struct sigaction sa;
  std::memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: blocking reads return (EINTR) and the loop sees the flag
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

}  // namespace

int main(int argc, char** argv) {
  install_signals();
  cli c;
  const int pr = parse_cli(argc, argv, c);
  if (pr >= 0) return pr;
  stop_flag stop{&g_stop};
  switch (c.cmd) {
    case command::list: return run_list(c);
    case command::describe: return run_describe(c);
    case command::track: return run_track(c, stop);
    case command::record: return run_record(c, stop);
    case command::replay: return run_replay(c, stop);
    case command::none: break;
  }
  return exit_usage;
}
