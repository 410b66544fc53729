#!/usr/bin/env bash
# Installs the Debian 12 packages the project builds, tests and runs with (as root, or via sudo),
# and the npm packages the live view's page is bundled from (web/package-lock.json, into
# web/node_modules: the build itself fetches nothing).
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  cmake g++ make ninja-build
  libeigen3-dev liburdfdom-dev libtinyxml2-dev nlohmann-json3-dev libcli11-dev
  libsimbody-dev libmujoco-dev  # the plant engines simbody and mujoco
  libwebsocketpp-dev libasio-dev  # the live view's WebSocket server (header-only)
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  libgtest-dev libbenchmark-dev liborocos-kdl-dev
  pybind11-dev python3-dev python3-numpy python3-matplotlib python3-pytest
  python3-distributed  # subtask.sweep on a Dask cluster
  zlib1g-dev libssl-dev  # CRC-32, SHA-256
  cargo rustc        # the Rust crates (rust/), offline
  pkgconf            # the C ABI's install test
  openssl            # subtask security init
  clang libclang-rt-14-dev  # scripts/fuzz.sh: libFuzzer, AddressSanitizer, UBSan
  iproute2 procps    # the tests: network namespaces, pgrep
  rt-tests           # bench/realtime_bench.py: cyclictest, the kernel's own wake-up latency
  mkdocs             # the documentation site (mkdocs.yml; the test docs_site)
  chromium           # the test live_page_chromium: the live view's page, headless
)
# The page's bundle and the tests that read MCAP files use npm packages; take Debian's Node.js
# only where no node/npm is installed (another distribution's nodejs would conflict with Debian's npm).
command -v npm >/dev/null 2>&1 || packages+=(nodejs npm)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
else
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  echo "install-deps: installing ${missing[*]}"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The page's packages, again only when its lockfile changed (the stamp is a copy of it).
if ! cmp -s web/package-lock.json web/node_modules/.installed-lock; then
  echo "install-deps: npm ci in web/"
  (cd web && timeout 600 npm ci --no-audit --no-fund --loglevel=error >/dev/null)
  cp web/package-lock.json web/node_modules/.installed-lock
fi
