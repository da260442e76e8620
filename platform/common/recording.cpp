// hid-recorder text format: writer, reader, and a recorder that works on any device.
#include <qorient/hid/recording.hpp>

#include <cstdio>
#include <fstream>
#include <sstream>

namespace qorient {
namespace hid {

namespace {

void append_hex(std::string& out, const std::uint8_t* data, std::size_t n) {
  static const char digits[] = "0123456789abcdef";
  for (std::size_t i = 0; i < n; ++i) {
    out += ' ';
    out += digits[data[i] >> 4];
    out += digits[data[i] & 0xF];
  }
}

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// Splits on spaces; no empty tokens.
std::vector<std::string_view> tokens(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\r')) ++i;
    const std::size_t b = i;
    while (i < s.size() && s[i] != ' ' && s[i] != '\t' && s[i] != '\r') ++i;
    if (i > b) out.push_back(s.substr(b, i - b));
  }
  return out;
}

bool parse_hex_number(std::string_view s, std::uint64_t max, std::uint64_t& out) {
  if (s.empty() || s.size() > 16) return false;
  std::uint64_t v = 0;
  for (char c : s) {
    const int h = hex_digit(c);
    if (h < 0) return false;
    v = v * 16u + static_cast<std::uint64_t>(h);
  }
  if (v > max) return false;
  out = v;
  return true;
}

bool parse_dec(std::string_view s, std::uint64_t max, std::uint64_t& out) {
  if (s.empty() || s.size() > 12) return false;
  std::uint64_t v = 0;
  for (char c : s) {
    if (c < '0' || c > '9') return false;
    v = v * 10u + static_cast<std::uint64_t>(c - '0');
  }
  if (v > max) return false;
  out = v;
  return true;
}

// "<size> <bytes...>" -> bytes; size must match.
bool parse_sized_bytes(const std::vector<std::string_view>& t, std::size_t first, std::vector<std::uint8_t>& out,
                       std::string& err) {
  std::uint64_t n = 0;
  if (t.size() <= first || !parse_dec(t[first], 1u << 20, n)) {
    err = "expected a byte count";
    return false;
  }
  if (t.size() - first - 1 != n) {
    err = "byte count " + std::to_string(n) + " but " + std::to_string(t.size() - first - 1) + " bytes";
    return false;
  }
  out.clear();
  for (std::size_t i = first + 1; i < t.size(); ++i) {
    std::uint64_t b = 0;
    if (t[i].size() != 2 || !parse_hex_number(t[i], 0xFF, b)) {
      err = "bad hex byte '" + std::string(t[i]) + "'";
      return false;
    }
    out.push_back(static_cast<std::uint8_t>(b));
  }
  return true;
}

}  // namespace

std::string format_event(std::uint64_t time_us, const std::uint8_t* data, std::size_t n) {
  char head[64];
  std::snprintf(head, sizeof head, "E: %06llu.%06llu %zu", static_cast<unsigned long long>(time_us / 1000000u),
                static_cast<unsigned long long>(time_us % 1000000u), n);
  std::string out = head;
  append_hex(out, data, n);
  out += '\n';
  return out;
}

std::string format_recording(const recording& r) {
  std::string out = "# qorient hid recording (hid-recorder format)\n";
  out += "R: " + std::to_string(r.descriptor.size());
  append_hex(out, r.descriptor.data(), r.descriptor.size());
  out += "\nN: " + r.name + "\n";
  char ids[48];
  std::snprintf(ids, sizeof ids, "I: %x %04x %04x\n", r.bus_type, r.vendor_id, r.product_id);
  out += ids;
  for (const auto& e : r.events) out += format_event(e.time_us, e.data.data(), e.data.size());
  return out;
}

recording_result parse_recording(std::string_view text, recording& out) {
  out = recording{};
  recording_result res;
  bool have_r = false;
  std::size_t line_no = 0;
  std::uint64_t last_t = 0;
  while (!text.empty()) {
    ++line_no;
    const std::size_t nl = text.find('\n');
    std::string_view line = text.substr(0, nl);
    text = nl == std::string_view::npos ? std::string_view{} : text.substr(nl + 1);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty() || line[0] == '#') continue;
    auto fail = [&](std::string msg) {
      res.st = status::bad_data;
      res.line = line_no;
      res.error = "line " + std::to_string(line_no) + ": " + msg;
      return res;
    };
    if (line.size() < 2 || line[1] != ':') return fail("expected 'X: ...'");
    const char kind = line[0];
    const std::string_view body = line.substr(2);
    std::string err;
    if (kind == 'N') {
      out.name = std::string(body.empty() || body[0] != ' ' ? body : body.substr(1));
    } else if (kind == 'R') {
      if (!parse_sized_bytes(tokens(body), 0, out.descriptor, err)) return fail("R: " + err);
      have_r = true;
    } else if (kind == 'I') {
      const auto t = tokens(body);
      std::uint64_t b = 0, v = 0, p = 0;
      if (t.size() != 3 || !parse_hex_number(t[0], 0xFFFF, b) || !parse_hex_number(t[1], 0xFFFF, v) ||
          !parse_hex_number(t[2], 0xFFFF, p))
        return fail("I: expected '<bus> <vid> <pid>' in hex");
      out.bus_type = static_cast<std::uint16_t>(b);
      out.vendor_id = static_cast<std::uint16_t>(v);
      out.product_id = static_cast<std::uint16_t>(p);
    } else if (kind == 'E') {
      const auto t = tokens(body);
      if (t.empty()) return fail("E: missing timestamp");
      const std::size_t dot = t[0].find('.');
      std::uint64_t sec = 0, usec = 0;
      if (dot == std::string_view::npos || !parse_dec(t[0].substr(0, dot), 1ull << 32, sec) ||
          t[0].size() - dot - 1 != 6 || !parse_dec(t[0].substr(dot + 1), 999999u, usec))
        return fail("E: bad timestamp '" + std::string(t[0]) + "' (want SECONDS.MICROSECONDS)");
      recording::event e{sec * 1000000u + usec, {}};
      if (!parse_sized_bytes(t, 1, e.data, err)) return fail("E: " + err);
      if (e.data.empty()) return fail("E: empty report");
      if (e.time_us < last_t) return fail("E: timestamps go backwards");
      last_t = e.time_us;
      out.events.push_back(std::move(e));
    } else if (kind == 'D' || kind == 'P') {
      // device number / physical path: not used
    } else {
      return fail(std::string("unknown line type '") + kind + "'");
    }
  }
  if (!have_r) {
    res.st = status::bad_data;
    res.line = line_no;
    res.error = "no R: (report descriptor) line";
  }
  return res;
}

recording_result load_recording(const std::string& path, recording& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    recording_result r;
    r.st = status::not_found;
    r.error = "cannot open " + path;
    return r;
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_recording(ss.str(), out);
}

status save_recording(const std::string& path, const recording& r, std::string* error) {
  std::ofstream o(path, std::ios::binary | std::ios::trunc);
  const std::string text = format_recording(r);
  o.write(text.data(), static_cast<std::streamsize>(text.size()));
  if (!o) {
    if (error != nullptr) *error = "cannot write " + path;
    return status::io_error;
  }
  return status::ok;
}

recording record(device& dev, std::size_t max_reports, std::uint64_t duration_us, int idle_timeout_ms) {
  recording r;
  const device_info& info = dev.info();
  r.name = info.product.empty() ? info.path : info.product;
  r.bus_type = info.bus_type;
  r.vendor_id = info.vendor_id;
  r.product_id = info.product_id;
  r.descriptor = dev.report_descriptor();
  std::uint8_t buf[4097];
  const std::uint64_t start = dev.now_us();
  std::uint64_t first = 0;
  while (r.events.size() < max_reports && dev.now_us() - start <= duration_us) {
    const int n = dev.read(buf, sizeof buf, idle_timeout_ms);
    if (n <= 0) break;
    const std::uint64_t t = dev.now_us();
    if (r.events.empty()) first = t;
    r.events.push_back(recording::event{t - first, std::vector<std::uint8_t>(buf, buf + n)});
  }
  return r;
}

}  // namespace hid
}  // namespace qorient
