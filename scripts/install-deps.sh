#!/usr/bin/env bash
# Installs, with apt-get, every Debian 12 package the project needs that is missing.
# Does nothing (and needs no network) when all of them are already there.
#
#   scripts/install-deps.sh           what `make`, `make test` and `make demo` need
#   scripts/install-deps.sh --fuzz    that and clang with its libFuzzer runtime (`make fuzz`)
set -euo pipefail

fuzz=0
for arg in "$@"; do
  case "$arg" in
    --fuzz) fuzz=1 ;;
    *) echo "install-deps: unknown option '$arg' (known: --fuzz)" >&2; exit 2 ;;
  esac
done

packages=(
  build-essential cmake pkg-config git clang-format
  libgtest-dev libgmock-dev libbenchmark-dev
  libeigen3-dev
  libompl-dev libboost-filesystem-dev
  libcgal-dev libgmp-dev libmpfr-dev
  libbox2d-dev
  libsqlite3-dev sqlite3
  libzstd-dev libxxhash-dev zlib1g-dev
  libpugixml-dev libcli11-dev nlohmann-json3-dev libfmt-dev
  # Only the four OpenCV modules the video writer uses (cmake/FindVsssOpenCV.cmake): Debian's
  # libopencv-dev would add every other module and 114 packages more (88 MB: Qt, VTK, Open MPI).
  libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev libopencv-videoio-dev
  libgraphviz-dev graphviz
  # Every figure is drawn with cairo (PNG, PDF; docs/figures.md) in DejaVu Sans, the family found
  # through fontconfig (also asked whether a --font is installed); the figure tests read the
  # PDFs back with Poppler's pdfinfo, pdffonts and pdftotext.
  libcairo2-dev libfontconfig-dev fonts-dejavu-core poppler-utils
  libprotobuf-dev protobuf-compiler
  # vsss view (docs/viewer.md): its HTTP server; and the browser its page is tested in.
  libcpp-httplib-dev chromium
  parallel slurm-wlm munge
)
# make fuzz only (docs/fuzzing.md): clang and its libFuzzer and sanitizer runtimes.
if [ "$fuzz" -eq 1 ]; then
  packages+=(clang libclang-rt-14-dev)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

# Node.js runs the MCAP export's independent reader (tests/mcap). A machine may already have its
# own node and npm (NodeSource's node bundles npm, and Debian's npm would conflict with it), so
# Debian's are installed only when the commands are missing, whatever dpkg knows.
command -v node >/dev/null 2>&1 || missing+=(nodejs)
command -v npm >/dev/null 2>&1 || missing+=(npm)

# The npm packages of tests/mcap (the MCAP reader) and tests/viewer (puppeteer-core, which drives
# Debian's chromium), exactly as each package-lock.json pins them, installed once (a copy of the
# lock file beside them says which): the tests download nothing.
install_npm_packages() {
  local root dir stamp
  root="$(cd "$(dirname "$0")/.." && pwd)"
  for dir in "$root/tests/mcap" "$root/tests/viewer"; do
    stamp="$dir/node_modules/.vsss-installed-lock.json"
    if cmp -s "$dir/package-lock.json" "$stamp"; then
      continue
    fi
    echo "install-deps: npm ci in ${dir#"$root"/}"
    (cd "$dir" && npm ci --ignore-scripts --no-audit --no-fund --loglevel=error)
    cp "$dir/package-lock.json" "$stamp"
  done
}

if [ ${#missing[@]} -eq 0 ]; then
  install_npm_packages
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then
  sudo=sudo
else
  sudo=
fi
# Debian starts a daemon's service when it installs it, and slurmctld's fails (and with it the
# install) without a cluster's /etc/slurm/slurm.conf: no service is started while installing
# (the tests start their own munged, slurmctld and slurmd). A policy already there is left alone.
policy=/usr/sbin/policy-rc.d
if [ ! -e "$policy" ]; then
  printf '#!/bin/sh\n# Written by install-deps.sh while it installs: start no service.\nexit 101\n' |
    $sudo tee "$policy" >/dev/null
  $sudo chmod 755 "$policy"
  trap '$sudo rm -f "$policy"' EXIT
fi
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
install_npm_packages
