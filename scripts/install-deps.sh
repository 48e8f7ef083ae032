#!/usr/bin/env bash
# Installs what Motive needs from Debian 12's packages, only what is missing.
set -euo pipefail
packages=(g++ cmake ninja-build ccache libeigen3-dev libboost-dev libboost-filesystem-dev
          nlohmann-json3-dev libyaml-cpp-dev libtbb-dev googletest libgtest-dev libbenchmark-dev
          libfcl-dev libpng-dev
          python3-minimal
          libhdf5-dev python3-h5py  # motive run --output run.h5
          chromium chromium-driver python3-selenium povray)
packages+=(python3-websocket)  # motive run --live: the end-to-end test's WebSocket client (Boost.Beast: libboost-dev)
packages+=(clang libclang-rt-14-dev)  # the fuzz preset (scripts/fuzz.sh): clang's libFuzzer and sanitizers
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# Node and npm (the replay page's build): Debian's nodejs and npm, unless the
# commands are there already (a nodejs from elsewhere, e.g. NodeSource's,
# carries its own npm and conflicts with Debian's npm package)
command -v node >/dev/null || missing+=(nodejs)
command -v npm >/dev/null || missing+=(npm)
if ((${#missing[@]})); then
  echo "installing: ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -q
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
