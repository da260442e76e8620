/* Guest-side helper of the e2e tests (docs/e2e.md), linked statically and copied into the initramfs.
 *   e2e-guest hex2bin              stdin: hex bytes (as shared/descriptors/\*.hex), stdout: the bytes
 *   e2e-guest play DEV FILE [FIRST [COUNT]]
 *                                  writes the reports of a hid-recorder FILE ("E: sec.usec size bytes..." lines),
 *                                  from the FIRST-th (0-based) on, COUNT of them (default all), to DEV (/dev/hidg0),
 *                                  one write() per report, paced by the recording's timestamps; each write waits at
 *                                  most 10 s for the USB host to take the previous report.
 *   e2e-guest as UID GID PROG [ARGS...]
 *                                  runs PROG as that user and group, without supplementary groups (an unprivileged
 *                                  user, for the permission-denied checks).
 * Exit: 0 done, 1 I/O error or timeout, 2 usage or bad file. */
#define _GNU_SOURCE
#include <errno.h>
#include <grp.h>
#include <fcntl.h>
#include <poll.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

static int hexval(int c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

static int hex2bin(void) {
  int c, hi = -1;
  while ((c = getchar()) != EOF) {
    if (c == ' ' || c == '\n' || c == '\r' || c == '\t') continue;
    const int v = hexval(c);
    if (v < 0) {
      fprintf(stderr, "e2e-guest: hex2bin: bad character 0x%02x\n", c);
      return 2;
    }
    if (hi < 0) {
      hi = v;
    } else {
      putchar(hi * 16 + v);
      hi = -1;
    }
  }
  if (hi >= 0) {
    fprintf(stderr, "e2e-guest: hex2bin: odd number of hex digits\n");
    return 2;
  }
  return fflush(stdout) == 0 ? 0 : 1;
}

static long long now_us(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (long long)ts.tv_sec * 1000000LL + ts.tv_nsec / 1000;
}

static void sleep_until(long long t_us) {
  for (;;) {
    const long long d = t_us - now_us();
    if (d <= 0) return;
    struct timespec ts = {(time_t)(d / 1000000), (long)(d % 1000000) * 1000L};
    if (nanosleep(&ts, NULL) == 0) return;
  }
}

static int play(const char* dev, const char* file, long first, long count) {
  FILE* f = fopen(file, "r");
  if (!f) {
    fprintf(stderr, "e2e-guest: %s: %s\n", file, strerror(errno));
    return 2;
  }
  const int fd = open(dev, O_WRONLY | O_NONBLOCK);
  if (fd < 0) {
    fprintf(stderr, "e2e-guest: %s: %s\n", dev, strerror(errno));
    fclose(f);
    return 1;
  }
  char line[8192];
  long index = 0, written = 0;
  long long t_first = -1, start = now_us();
  int rc = 0;
  while (fgets(line, sizeof line, f)) {
    if (strncmp(line, "E: ", 3) != 0) continue;
    if (index++ < first) continue;
    if (count >= 0 && written >= count) break;
    long sec = 0, usec = 0, size = 0;
    int used = 0;
    if (sscanf(line + 3, "%ld.%ld %ld%n", &sec, &usec, &size, &used) != 3 || size <= 0 || size > 1024) {
      fprintf(stderr, "e2e-guest: %s: bad E: line %ld\n", file, index - 1);
      rc = 2;
      break;
    }
    unsigned char buf[1024];
    const char* p = line + 3 + used;
    for (long i = 0; i < size; ++i) {
      unsigned v;
      int n = 0;
      if (sscanf(p, " %2x%n", &v, &n) != 1) {
        fprintf(stderr, "e2e-guest: %s: E: line %ld has fewer than %ld bytes\n", file, index - 1, size);
        fclose(f);
        close(fd);
        return 2;
      }
      buf[i] = (unsigned char)v;
      p += n;
    }
    const long long t = sec * 1000000LL + usec;
    if (t_first < 0) t_first = t;
    sleep_until(start + (t - t_first));
    struct pollfd pfd = {fd, POLLOUT, 0};
    const int pr = poll(&pfd, 1, 10000);
    if (pr <= 0) {
      fprintf(stderr, "e2e-guest: %s: report %ld: %s\n", dev, index - 1,
              pr == 0 ? "host did not take the previous report within 10 s" : strerror(errno));
      rc = 1;
      break;
    }
    const ssize_t w = write(fd, buf, (size_t)size);
    if (w != (ssize_t)size) {
      fprintf(stderr, "e2e-guest: %s: report %ld: write gave %zd: %s\n", dev, index - 1, w,
              w < 0 ? strerror(errno) : "short write");
      rc = 1;
      break;
    }
    ++written;
  }
  fclose(f);
  close(fd);
  fprintf(stderr, "e2e-guest: wrote %ld reports to %s\n", written, dev);
  return rc;
}

static int run_as(const char* uid, const char* gid, char** argv) {
  const gid_t g = (gid_t)strtoul(gid, NULL, 10);
  const uid_t u = (uid_t)strtoul(uid, NULL, 10);
  if (setgroups(0, NULL) != 0 || setgid(g) != 0 || setuid(u) != 0) {
    fprintf(stderr, "e2e-guest: cannot become %s:%s: %s\n", uid, gid, strerror(errno));
    return 1;
  }
  execvp(argv[0], argv);
  fprintf(stderr, "e2e-guest: %s: %s\n", argv[0], strerror(errno));
  return 127;
}

int main(int argc, char** argv) {
  if (argc == 2 && strcmp(argv[1], "hex2bin") == 0) return hex2bin();
  if (argc >= 5 && strcmp(argv[1], "as") == 0) return run_as(argv[2], argv[3], argv + 4);
  if (argc >= 4 && argc <= 6 && strcmp(argv[1], "play") == 0) {
    const long first = argc >= 5 ? strtol(argv[4], NULL, 10) : 0;
    const long count = argc >= 6 ? strtol(argv[5], NULL, 10) : -1;
    return play(argv[2], argv[3], first, count);
  }
  fprintf(stderr, "usage: e2e-guest hex2bin | e2e-guest play DEV FILE [FIRST [COUNT]]"
                  " | e2e-guest as UID GID PROG...\n");
  return 2;
}
