#include "tool_support.hpp"

#include <cctype>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#ifndef QORIENT_HID_BIN
#error "QORIENT_HID_BIN (path of the qorient-hid binary) must be defined"
#endif

namespace tool_test {
namespace {

std::vector<char*> argv_of(const std::vector<std::string>& args, std::vector<std::string>& store) {
  store.clear();
  store.push_back(QORIENT_HID_BIN);
  for (const std::string& a : args) store.push_back(a);
  std::vector<char*> v;
  for (std::string& s : store) v.push_back(&s[0]);
  v.push_back(nullptr);
  return v;
}

int status_code(int st) {
  if (WIFEXITED(st)) return WEXITSTATUS(st);
  if (WIFSIGNALED(st)) return 128 + WTERMSIG(st);
  return -1;
}

using clock_t_ = std::chrono::steady_clock;

long elapsed_ms(clock_t_::time_point t0) {
  return static_cast<long>(std::chrono::duration_cast<std::chrono::milliseconds>(clock_t_::now() - t0).count());
}

}  // namespace

run_result run(const std::vector<std::string>& args, int timeout_ms, int signal_after_ms, int sig, bool as_nobody) {
  run_result r;
  int out[2], err[2];
  if (pipe(out) != 0 || pipe(err) != 0) return r;
  std::vector<std::string> store;
  std::vector<char*> av = argv_of(args, store);
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(out[1], 1);
    dup2(err[1], 2);
    close(out[0]);
    close(err[0]);
    close(out[1]);
    close(err[1]);
    const int devnull = open("/dev/null", O_RDONLY);
    if (devnull >= 0) dup2(devnull, 0);
    if (as_nobody && geteuid() == 0 && (setgid(65534) != 0 || setuid(65534) != 0)) _exit(126);
    execv(av[0], av.data());
    _exit(127);
  }
  close(out[1]);
  close(err[1]);
  const auto t0 = clock_t_::now();
  bool signalled = false, timed_out = false;
  pollfd fds[2] = {{out[0], POLLIN, 0}, {err[0], POLLIN, 0}};
  int open_fds = 2;
  char buf[4096];
  while (open_fds > 0) {
    const int rc = poll(fds, 2, 20);
    if (rc < 0 && errno != EINTR) break;
    for (int i = 0; i < 2; ++i) {
      if (fds[i].fd < 0 || !(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      const ssize_t n = read(fds[i].fd, buf, sizeof buf);
      if (n > 0) {
        (i == 0 ? r.out : r.err).append(buf, static_cast<std::size_t>(n));
      } else {
        close(fds[i].fd);
        fds[i].fd = -1;
        --open_fds;
      }
    }
    const long ms = elapsed_ms(t0);
    if (signal_after_ms >= 0 && !signalled && ms >= signal_after_ms) {
      kill(pid, sig);
      signalled = true;
    }
    if (ms > timeout_ms && !timed_out) {
      kill(pid, SIGKILL);
      timed_out = true;
    }
  }
  for (pollfd& f : fds)
    if (f.fd >= 0) close(f.fd);
  int st = 0;
  waitpid(pid, &st, 0);
  r.code = timed_out ? -1 : status_code(st);
  return r;
}

run_result run_pty(const std::vector<std::string>& args, int timeout_ms) {
  run_result r;
  std::vector<std::string> store;
  std::vector<char*> av = argv_of(args, store);
  int master = -1;
  winsize ws{};
  ws.ws_row = 40;
  ws.ws_col = 120;
  const pid_t pid = forkpty(&master, nullptr, nullptr, &ws);
  if (pid < 0) return r;
  if (pid == 0) {
    execv(av[0], av.data());
    _exit(127);
  }
  const auto t0 = clock_t_::now();
  bool timed_out = false;
  char buf[4096];
  for (;;) {
    pollfd f{master, POLLIN, 0};
    const int rc = poll(&f, 1, 20);
    if (rc > 0) {
      const ssize_t n = read(master, buf, sizeof buf);
      if (n <= 0) break;  // EIO once the child has exited and closed the terminal
      r.out.append(buf, static_cast<std::size_t>(n));
    }
    if (elapsed_ms(t0) > timeout_ms) {
      kill(pid, SIGKILL);
      timed_out = true;
      break;
    }
  }
  close(master);
  int st = 0;
  waitpid(pid, &st, 0);
  r.code = timed_out ? -1 : status_code(st);
  return r;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> v;
  std::istringstream in(text);
  std::string l;
  while (std::getline(in, l)) v.push_back(l);
  return v;
}

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> v;
  std::string cur;
  for (char c : line) {
    if (c == ',') {
      v.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  v.push_back(cur);
  return v;
}

std::string read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

std::string temp_path(const std::string& name) {
  const char* dir = std::getenv("TMPDIR");
  return std::string(dir != nullptr && *dir ? dir : "/tmp") + "/qorient-hid-test-" + std::to_string(getpid()) + "-" +
         name;
}

const json* json::get(const std::string& key) const {
  for (const auto& kv : obj)
    if (kv.first == key) return &kv.second;
  return nullptr;
}

namespace {

struct json_parser {
  const std::string& s;
  std::size_t i = 0;
  std::string err;

  void ws() {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\n' || s[i] == '\r')) ++i;
  }
  bool fail(const std::string& m) {
    if (err.empty()) err = m + " at offset " + std::to_string(i);
    return false;
  }
  bool lit(const char* w) {
    const std::size_t n = std::strlen(w);
    if (s.compare(i, n, w) != 0) return fail(std::string("expected ") + w);
    i += n;
    return true;
  }
  bool string(std::string& out) {
    if (i >= s.size() || s[i] != '"') return fail("expected string");
    ++i;
    while (i < s.size() && s[i] != '"') {
      const unsigned char c = static_cast<unsigned char>(s[i]);
      if (c < 0x20) return fail("control character in string");
      if (c == '\\') {
        ++i;
        if (i >= s.size()) return fail("bad escape");
        const char e = s[i];
        if (e == 'u') {
          if (i + 4 >= s.size()) return fail("bad \\u escape");
          for (int k = 1; k <= 4; ++k)
            if (!std::isxdigit(static_cast<unsigned char>(s[i + static_cast<std::size_t>(k)])))
              return fail("bad \\u escape");
          out += '?';
          i += 4;
        } else if (std::strchr("\"\\/bfnrt", e) != nullptr) {
          out += e;
        } else {
          return fail("bad escape");
        }
        ++i;
      } else {
        out += static_cast<char>(c);
        ++i;
      }
    }
    if (i >= s.size()) return fail("unterminated string");
    ++i;
    return true;
  }
  bool number(double& out) {
    const std::size_t st = i;
    if (i < s.size() && s[i] == '-') ++i;
    if (i >= s.size() || !std::isdigit(static_cast<unsigned char>(s[i]))) return fail("bad number");
    if (s[i] == '0') {
      ++i;
    } else {
      while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
    }
    if (i < s.size() && s[i] == '.') {
      ++i;
      if (i >= s.size() || !std::isdigit(static_cast<unsigned char>(s[i]))) return fail("bad fraction");
      while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
    }
    if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
      ++i;
      if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
      if (i >= s.size() || !std::isdigit(static_cast<unsigned char>(s[i]))) return fail("bad exponent");
      while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
    }
    out = std::strtod(s.substr(st, i - st).c_str(), nullptr);
    return true;
  }
  bool value(json& v, int depth) {
    if (depth > 64) return fail("too deep");
    ws();
    if (i >= s.size()) return fail("unexpected end");
    const char c = s[i];
    if (c == '{') {
      v.kind = json::object_v;
      ++i;
      ws();
      if (i < s.size() && s[i] == '}') {
        ++i;
        return true;
      }
      for (;;) {
        ws();
        std::string k;
        if (!string(k)) return false;
        ws();
        if (i >= s.size() || s[i] != ':') return fail("expected ':'");
        ++i;
        json x;
        if (!value(x, depth + 1)) return false;
        v.obj.emplace_back(k, std::move(x));
        ws();
        if (i < s.size() && s[i] == ',') {
          ++i;
          continue;
        }
        if (i < s.size() && s[i] == '}') {
          ++i;
          return true;
        }
        return fail("expected ',' or '}'");
      }
    }
    if (c == '[') {
      v.kind = json::array_v;
      ++i;
      ws();
      if (i < s.size() && s[i] == ']') {
        ++i;
        return true;
      }
      for (;;) {
        json x;
        if (!value(x, depth + 1)) return false;
        v.arr.push_back(std::move(x));
        ws();
        if (i < s.size() && s[i] == ',') {
          ++i;
          continue;
        }
        if (i < s.size() && s[i] == ']') {
          ++i;
          return true;
        }
        return fail("expected ',' or ']'");
      }
    }
    if (c == '"') {
      v.kind = json::string_v;
      return string(v.str);
    }
    if (c == 't' || c == 'f') {
      v.kind = json::bool_v;
      v.b = c == 't';
      return lit(c == 't' ? "true" : "false");
    }
    if (c == 'n') {
      v.kind = json::null_v;
      return lit("null");
    }
    v.kind = json::number_v;
    return number(v.num);
  }
};

}  // namespace

bool parse_json(const std::string& text, json& out, std::string& error) {
  json_parser p{text, 0, {}};
  out = json{};
  if (!p.value(out, 0)) {
    error = p.err;
    return false;
  }
  p.ws();
  if (p.i != text.size()) {
    error = "trailing characters at offset " + std::to_string(p.i);
    return false;
  }
  return true;
}

namespace {

bool name_char(char c, bool first) {
  const unsigned char u = static_cast<unsigned char>(c);
  if (std::isalpha(u) || c == '_' || c == ':' || u >= 0x80) return true;
  return !first && (std::isdigit(u) || c == '-' || c == '.');
}

bool check_text(const std::string& t, std::string& error) {
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] == '<') {
      error = "'<' in text";
      return false;
    }
    if (t[i] != '&') continue;
    const std::size_t semi = t.find(';', i);
    if (semi == std::string::npos) {
      error = "unterminated entity";
      return false;
    }
    const std::string ent = t.substr(i + 1, semi - i - 1);
    if (ent != "amp" && ent != "lt" && ent != "gt" && ent != "quot" && ent != "apos" &&
        !(ent.size() > 1 && ent[0] == '#')) {
      error = "unknown entity &" + ent + ";";
      return false;
    }
    i = semi;
  }
  return true;
}

}  // namespace

bool xml_well_formed(const std::string& s, std::string& error) {
  std::vector<std::string> stack;
  std::size_t i = 0;
  bool root_seen = false, root_closed = false;
  while (i < s.size()) {
    if (s[i] != '<') {
      const std::size_t next = s.find('<', i);
      const std::string text = s.substr(i, next == std::string::npos ? std::string::npos : next - i);
      if (stack.empty()) {
        for (char c : text)
          if (!std::isspace(static_cast<unsigned char>(c))) {
            error = "text outside the root element";
            return false;
          }
      } else if (!check_text(text, error)) {
        return false;
      }
      if (next == std::string::npos) break;
      i = next;
      continue;
    }
    if (s.compare(i, 5, "<?xml") == 0) {
      if (i != 0) {
        error = "XML declaration not at the start";
        return false;
      }
      const std::size_t e = s.find("?>", i);
      if (e == std::string::npos) {
        error = "unterminated XML declaration";
        return false;
      }
      i = e + 2;
      continue;
    }
    if (s.compare(i, 4, "<!--") == 0) {
      const std::size_t e = s.find("-->", i);
      if (e == std::string::npos) {
        error = "unterminated comment";
        return false;
      }
      i = e + 3;
      continue;
    }
    const bool closing = i + 1 < s.size() && s[i + 1] == '/';
    std::size_t j = i + (closing ? 2 : 1);
    const std::size_t name_start = j;
    if (j >= s.size() || !name_char(s[j], true)) {
      error = "bad tag name at offset " + std::to_string(i);
      return false;
    }
    while (j < s.size() && name_char(s[j], false)) ++j;
    const std::string name = s.substr(name_start, j - name_start);
    if (closing) {
      while (j < s.size() && std::isspace(static_cast<unsigned char>(s[j]))) ++j;
      if (j >= s.size() || s[j] != '>') {
        error = "bad closing tag </" + name;
        return false;
      }
      if (stack.empty() || stack.back() != name) {
        error = "mismatched </" + name + ">";
        return false;
      }
      stack.pop_back();
      if (stack.empty()) root_closed = true;
      i = j + 1;
      continue;
    }
    if (root_closed) {
      error = "second root element <" + name + ">";
      return false;
    }
    std::vector<std::string> attrs;
    bool self_close = false;
    for (;;) {
      while (j < s.size() && std::isspace(static_cast<unsigned char>(s[j]))) ++j;
      if (j >= s.size()) {
        error = "unterminated tag <" + name;
        return false;
      }
      if (s[j] == '>') {
        ++j;
        break;
      }
      if (s[j] == '/' && j + 1 < s.size() && s[j + 1] == '>') {
        self_close = true;
        j += 2;
        break;
      }
      const std::size_t an = j;
      if (!name_char(s[j], true)) {
        error = "bad attribute in <" + name + ">";
        return false;
      }
      while (j < s.size() && name_char(s[j], false)) ++j;
      const std::string attr = s.substr(an, j - an);
      for (const std::string& a : attrs)
        if (a == attr) {
          error = "duplicate attribute " + attr;
          return false;
        }
      attrs.push_back(attr);
      if (j >= s.size() || s[j] != '=') {
        error = "attribute " + attr + " without value";
        return false;
      }
      ++j;
      if (j >= s.size() || (s[j] != '"' && s[j] != '\'')) {
        error = "unquoted attribute " + attr;
        return false;
      }
      const char q = s[j];
      const std::size_t e = s.find(q, j + 1);
      if (e == std::string::npos) {
        error = "unterminated attribute " + attr;
        return false;
      }
      if (!check_text(s.substr(j + 1, e - j - 1), error)) return false;
      j = e + 1;
    }
    root_seen = true;
    if (!self_close) stack.push_back(name);
    else if (stack.empty()) root_closed = true;
    i = j;
  }
  if (!stack.empty()) {
    error = "unclosed <" + stack.back() + ">";
    return false;
  }
  if (!root_seen) {
    error = "no root element";
    return false;
  }
  return true;
}

}  // namespace tool_test
