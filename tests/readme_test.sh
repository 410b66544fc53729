#!/usr/bin/env bash
# Every `sh` block of README.md and then of the documentation's pages in the order of the site's
# navigation (mkdocs.yml), as a user would type them, so the docs cannot drift: any command that
# fails (a background one included, at its block's `wait`) fails the test. Every page of docs/
# must be in the navigation. The two set-up commands (a `sh setup` block) are what CI itself
# runs, and a `sh bench` block is run by a test of its own (briefly), so neither is run here.
# The blocks run in a fresh folder holding copies of the repository's small folders and the
# build, in namespaces of the test's own: a loopback-only network, and its own /dev/shm and /opt
# (Getting started installs to /opt/subtask), so the default DDS domain meets no other run.
#   usage: readme_test.sh BUILD_DIR SOURCE_DIR
set -uo pipefail
build=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
. "$(dirname "$0")/common.sh"

# The README is the front door: what, a picture, two commands, links; the rest is in docs/.
lines=$(wc -l <"$src/README.md")
[ "$lines" -le 200 ] || fail "README.md has $lines lines (at most 200: move the rest to docs/)"

work=$tmp/work
mkdir -p "$work/blocks"
for d in configs robots examples c; do cp -r "$src/$d" "$work/"; done
mkdir "$work/rust" && (cd "$src/rust" && tar cf - --exclude=target .) | (cd "$work/rust" && tar xf -)
ln -s "$build" "$work/build"

# Each block as a script: it stops at the first failing command; `wait` waits for every
# background job of the block and fails if one did (bash's own forgets the exit codes).
/usr/bin/python3 - "$work/blocks" "$src" <<'PY' || fail "the pages' sh blocks"
import glob, os, re, sys
out, src = sys.argv[1], sys.argv[2]
nav = re.findall(r"^\s*- (?:[^:\n]+: )?([\w./-]+\.md)\s*$", open(f"{src}/mkdocs.yml").read(), re.M)
pages = [f"{src}/docs/{page}" for page in nav]
missing = sorted(set(glob.glob(f"{src}/docs/*.md")) - set(pages))
assert not missing, f"pages not in mkdocs.yml's nav: {missing}"
preamble = """pids=()
trap '[ -n "${!:-}" ] && pids+=("$!")' DEBUG
wait() { local failed=0 p; for p in $(printf '%s\\n' "${pids[@]}" | sort -u); do builtin wait "$p" || failed=1; done; return $failed; }
set -e
"""
n, block = 0, None
for path in [f"{src}/README.md"] + pages:
    name = os.path.relpath(path, src)
    for number, line in enumerate(open(path).read().split("\n"), 1):
        if block is None and line.strip() == "```sh":
            block, start = [], number
        elif block is not None and line.startswith("```"):
            n += 1
            with open(f"{out}/{n:02d}.sh", "w") as f:
                f.write(f"# {name} line {start}\n{preamble}" + "\n".join(block) + "\nwait\n")
            block = None
        elif block is not None:
            block.append(line)
    assert block is None, path
assert n > 0
print(n, "blocks")
PY

unshare -rnm bash -c '
  ip link set lo up && mount -t tmpfs tmpfs /dev/shm && mount -t tmpfs tmpfs /opt || exit 77
  cd "$1" || exit 1
  for b in blocks/*.sh; do
    echo "== $(head -1 "$b")"
    start=$(date +%s)
    bash "$b" >"$b.out" 2>&1 || { tail -40 "$b.out"; echo "FAILED: $(head -1 "$b")"; exit 1; }
    echo "   ok in $(( $(date +%s) - start )) s"
  done' _ "$work"
code=$?
[ $code -eq 77 ] && { echo "no network or mount namespace here"; exit 77; }
[ $code -eq 0 ] || fail "a README command failed"
pass
