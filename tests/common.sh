# What the end-to-end test scripts share. Sourced once they have set case_name, bin and domain.

fail() { echo "FAIL: $*"; echo "0 passed, 1 failed"; exit 1; }
pass() { echo "1 passed, 0 failed"; exit 0; }

# Topics named after this build and case: suites of two checkouts on one host never match.
suite=$(echo "$bin" | md5sum | cut -c1-8)
prefix=test_${suite}_${case_name}/
dds=(--set "dds.domain=$domain" --set "dds.prefix=$prefix")

# wait_until SECONDS PID COMMAND...: true once COMMAND succeeds, polled every 0.1 s; false if it
# still fails once PID has exited or SECONDS have passed. A generous deadline, never a fixed sleep.
wait_until() {
  local deadline=$(($(date +%s) + $1)) pid=$2
  shift 2
  until "$@"; do
    if ! kill -0 "$pid" 2>/dev/null || [ "$(date +%s)" -ge "$deadline" ]; then
      "$@"
      return
    fi
    sleep 0.1
  done
}
# larger_than FILE BYTES: whether FILE exists and holds more than BYTES.
larger_than() { [ "$(stat -c %s "$1" 2>/dev/null || echo 0)" -gt "$2" ]; }
# exited PID: whether the process has ended.
exited() { ! kill -0 "$1" 2>/dev/null; }
