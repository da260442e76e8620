# Guest helpers for the generated /e2e/scenario.sh. fd 3 is the result channel (ttyS1).

say() { echo "$*" >&3; }

now() { cut -d' ' -f1 /proc/uptime; }

# step NAME SECONDS CMD...: run CMD with a timeout; its stdout between @@BEGIN/@@STDERR, stderr after it.
step() {
  name=$1 secs=$2
  shift 2
  say "@@BEGIN $name $(now)"
  timeout "$secs" "$@" >&3 2>/tmp/step.err
  rc=$?
  say "@@STDERR $name"
  cat /tmp/step.err >&3
  say "@@END $name rc=$rc $(now)"
  return $rc
}

# wait_path PATH SECONDS: wait until PATH exists.
wait_path() {
  n=$(($2 * 20))
  while [ ! -e "$1" ]; do
    n=$((n - 1))
    [ $n -gt 0 ] || { say "@@FAIL timeout waiting for $1"; return 1; }
    usleep 50000
  done
}

# wait_glob 'PATTERN' SECONDS: wait until a path matches the shell glob PATTERN; prints the first match.
wait_glob() {
  n=$(($2 * 20))
  while :; do
    for p in $1; do
      if [ -e "$p" ]; then
        echo "$p"
        return 0
      fi
    done
    n=$((n - 1))
    [ $n -gt 0 ] || { say "@@FAIL timeout waiting for $1"; return 1; }
    usleep 50000
  done
}

# wait_gone 'PATTERN' SECONDS: wait until no path matches PATTERN.
wait_gone() {
  n=$(($2 * 20))
  while :; do
    found=0
    for p in $1; do [ -e "$p" ] && found=1; done
    [ $found -eq 1 ] || return 0
    n=$((n - 1))
    [ $n -gt 0 ] || { say "@@FAIL timeout waiting for $1 to go away"; return 1; }
    usleep 50000
  done
}

# wait_lines FILE N SECONDS: wait until FILE has at least N lines.
wait_lines() {
  n=$(($3 * 20))
  while [ "$(wc -l < "$1" 2>/dev/null || echo 0)" -lt "$2" ]; do
    n=$((n - 1))
    [ $n -gt 0 ] || { say "@@FAIL timeout waiting for $2 lines in $1 (have $(wc -l < "$1" 2>/dev/null))"; return 1; }
    usleep 50000
  done
}

# wait_text FILE TEXT SECONDS: wait until FILE contains TEXT.
wait_text() {
  n=$(($3 * 20))
  while ! grep -q "$2" "$1" 2>/dev/null; do
    n=$((n - 1))
    [ $n -gt 0 ] || { say "@@FAIL timeout waiting for '$2' in $1"; return 1; }
    usleep 50000
  done
}

# start_udevd: systemd-udevd without rules, so that libusb (built with udev) hears about replugged devices.
start_udevd() {
  mkdir -p /run/udev /etc/udev/rules.d
  /lib/systemd/systemd-udevd --daemon >/dev/null 2>&1 || { say "@@FAIL systemd-udevd did not start"; return 1; }
  i=0
  while [ ! -e /run/udev/control ] && [ $i -lt 100 ]; do usleep 50000; i=$((i + 1)); done
}

# wait_open PID SECONDS: wait until process PID has a HID device open (hidraw node or usbfs file).
wait_open() {
  n=$(($2 * 20))
  while :; do
    if ls -l "/proc/$1/fd" 2>/dev/null | grep -qE '/dev/(hidraw[0-9]+|bus/usb/)'; then
      return 0
    fi
    kill -0 "$1" 2>/dev/null || { say "@@FAIL process $1 ended before opening the device"; return 1; }
    n=$((n - 1))
    [ $n -gt 0 ] || { say "@@FAIL timeout waiting for process $1 to open the device"; return 1; }
    usleep 50000
  done
}

# wait_reader PID BACKEND SECONDS: wait until process PID reads the device. hidraw: it has the node open. libusb:
# hidapi has also detached usbhid (the hidraw node is gone); until then the kernel may still poll the device (its
# input handlers keep it open) and take reports meant for PID.
wait_reader() {
  wait_open "$1" "$3" || return 1
  if [ "$2" = libusb ]; then
    wait_gone '/dev/hidraw*' "$3" || return 1
  fi
  usleep 200000
}

# bg_begin NAME SECONDS CMD...: start CMD in the background (stdout to the channel); sets $bg_pid.
bg_begin() {
  bg_name=$1 secs=$2
  shift 2
  say "@@BEGIN $bg_name $(now)"
  timeout "$secs" "$@" >&3 2>"/tmp/$bg_name.err" &
  bg_pid=$!
}

# bgf_begin NAME SECONDS CMD...: as bg_begin, but stdout goes to a file that bg_end copies to the channel (for
# steps that run while other steps write to the channel).
bgf_begin() {
  bg_name=$1 secs=$2
  shift 2
  timeout "$secs" "$@" >"/tmp/$bg_name.out" 2>"/tmp/$bg_name.err" &
  bg_pid=$!
}

# side_begin NAME SECONDS CMD... / side_end FILE: a second background process (e.g. a recorder next to a tracker);
# side_end waits for it and puts FILE (what it wrote) into section NAME.
side_begin() {
  side_name=$1 secs=$2
  shift 2
  timeout "$secs" "$@" >/dev/null 2>"/tmp/$side_name.err" &
  side_pid=$!
}
side_end() {
  wait "$side_pid"
  rc=$?
  say "@@BEGIN $side_name $(now)"
  cat "$1" >&3 2>/dev/null
  say "@@STDERR $side_name"
  cat "/tmp/$side_name.err" >&3
  say "@@END $side_name rc=$rc $(now)"
}

# bg_end: wait for the background step and close its section.
bg_end() {
  wait "$bg_pid"
  rc=$?
  if [ -e "/tmp/$bg_name.out" ]; then
    say "@@BEGIN $bg_name $(now)"
    cat "/tmp/$bg_name.out" >&3
  fi
  say "@@STDERR $bg_name"
  cat "/tmp/$bg_name.err" >&3
  say "@@END $bg_name rc=$rc $(now)"
  return $rc
}

# gadget_create NAME VID PID REPORT_LEN DESCRIPTOR_HEX_FILE: a configfs HID gadget, not yet bound.
gadget_create() {
  g=/sys/kernel/config/usb_gadget/$1
  mkdir -p "$g" || return 1
  echo "0x$2" > "$g/idVendor"
  echo "0x$3" > "$g/idProduct"
  echo 0x0200 > "$g/bcdUSB"
  mkdir -p "$g/strings/0x409"
  echo qorient > "$g/strings/0x409/manufacturer"
  echo "e2e $1" > "$g/strings/0x409/product"
  echo e2e0001 > "$g/strings/0x409/serialnumber"
  mkdir -p "$g/configs/c.1/strings/0x409"
  echo "e2e" > "$g/configs/c.1/strings/0x409/configuration"
  echo 100 > "$g/configs/c.1/MaxPower"
  mkdir -p "$g/functions/hid.usb0"
  echo 0 > "$g/functions/hid.usb0/protocol"
  echo 0 > "$g/functions/hid.usb0/subclass"
  echo "$4" > "$g/functions/hid.usb0/report_length"
  e2e-guest hex2bin < "$5" > "$g/functions/hid.usb0/report_desc" || return 1
  ln -s "$g/functions/hid.usb0" "$g/configs/c.1/" || return 1
}

gadget_bind() { ls /sys/class/udc > "/sys/kernel/config/usb_gadget/$1/UDC"; }
gadget_unbind() { echo "" > "/sys/kernel/config/usb_gadget/$1/UDC"; }
