# What the end-to-end test scripts share (sourced).

fail() { echo "FAIL: $*"; echo "0 passed, 1 failed"; exit 1; }
pass() { echo "1 passed, 0 failed"; exit 0; }

# field FILE EXPR: the value at EXPR, Python subscripts such as "['steps']", of the JSON in FILE.
field() { /usr/bin/python3 -c "import json,sys; print(json.load(open(sys.argv[1]))$2)" "$1"; }

# case_topics BIN NAME DOMAIN: sets topic_prefix and dds (the --set arguments) of case NAME of
# the suite built into BIN. Topics named after the build and the case: the suites of two
# checkouts on one host never match.
case_topics() {
  topic_prefix=test_$(echo "$1" | md5sum | cut -c1-8)_$2/
  dds=(--set "dds.domain=$3" --set "dds.prefix=$topic_prefix")
}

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

# in_own_namespaces SCRIPT ARG...: unless this is already its re-run, runs SCRIPT again in user,
# network and mount namespaces of its own (loopback up, a private /dev/shm); a test exits 77
# (skipped) where they cannot be made, and fails under CI. Work that needs the network (npm)
# comes before it, in `namespaced || ...`.
namespaced() { [ -n "${SUBTASK_TEST_NAMESPACED:-}" ]; }
in_own_namespaces() {
  namespaced && return 0
  if ! unshare -rnm true 2>/dev/null; then
    [ "${CI:-}" = "true" ] && fail "CI needs user, network and mount namespaces (unshare -rnm failed)"
    echo "SKIP: no user, network and mount namespaces here"
    exit 77
  fi
  SUBTASK_TEST_NAMESPACED=1 exec unshare -rnm bash -c \
    'ip link set lo up && mount -t tmpfs tmpfs /dev/shm && exec bash "$0" "$@"' "$@"
}

# foxglove_packages BUILD SRC: tests/foxglove (its lockfile's npm packages, from the registry,
# and its scripts) installed in BUILD/foxglove once for all the tests that use it, under a lock
# (they may start at once); the folder in $js. Fails the test if npm ci does.
foxglove_packages() {
  js=$1/foxglove
  mkdir -p "$js"
  (
    flock 9
    want=$(cat "$2/tests/foxglove/package-lock.json" "$2"/tests/foxglove/*.mjs | sha256sum)
    [ "$(cat "$js/.installed" 2>/dev/null)" = "$want" ] && exit 0
    rm -f "$js/.installed"
    cp "$2"/tests/foxglove/package.json "$2"/tests/foxglove/package-lock.json "$2"/tests/foxglove/*.mjs "$js/"
    (cd "$js" && timeout 600 npm ci --no-audit --no-fund --loglevel=error >/dev/null) || exit 1
    echo "$want" >"$js/.installed"
  ) 9>"$js.lock" || fail "npm ci of tests/foxglove's packages into $js failed"
}
