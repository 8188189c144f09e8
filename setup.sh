#!/usr/bin/env bash
# One entry point for CGAL Head Features on a fresh Debian bookworm machine.
#   ./setup.sh deps     install the Debian packages the project needs (when missing)
#   ./setup.sh samples  extract the sample heads and LiDAR sample into .samples/
#   ./setup.sh build    configure and build (Release) into build/
#   ./setup.sh test     deps + samples + build + ctest
#   ./setup.sh demo     deps + samples + build head_features only + the head pipeline on mannequin-devil.off
#   ./setup.sh sanitize deps + samples + the readers' tests under ASan + UBSan, in build-sanitize/
#   ./setup.sh fuzz     clang-14 + libFuzzer, then tools/fuzz/run.sh (each harness 60 s)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
cd "$here"
build_dir="${HF_BUILD_DIR:-$here/build}"
samples_dir="$here/.samples"
jobs="$(nproc 2>/dev/null || echo 2)"

# gdal-bin: the tests read the GeoTIFF and GeoJSON outputs back with gdalinfo/ogrinfo;
# python3-numpy, python3-scipy: the forestry scorer the crown tests compare against
packages=(build-essential cmake ninja-build ccache pkg-config python3
          libcgal-dev libeigen3-dev libboost-dev libgmp-dev libmpfr-dev nlohmann-json3-dev
          libgtest-dev libgmock-dev libbenchmark-dev libpng-dev
          libgdal-dev libopencv-imgproc-dev
          gdal-bin python3-numpy python3-scipy)

as_root() { if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi; }

deps() {
  local missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
  done
  if [ "${#missing[@]}" -gt 0 ]; then
    echo "setup: installing ${missing[*]}"
    as_root apt-get update -qq
    DEBIAN_FRONTEND=noninteractive as_root apt-get install -y -qq --no-install-recommends "${missing[@]}"
  fi
}

# CGAL's sample data ships in libcgal-demo; take the archive from the installed package
# when present, else download the .deb and unpack it without installing it.
samples() {
  local wanted=(data/meshes/mannequin-devil.off data/meshes/head.off data/meshes/nefertiti.off
                data/meshes/man.off data/points_3/b9_training.ply)
  local have=1
  for f in "${wanted[@]}"; do [ -s "$samples_dir/$(basename "$f")" ] || have=0; done
  [ "$have" -eq 1 ] && return 0
  mkdir -p "$samples_dir"
  local archive=/usr/share/doc/libcgal-dev/data.tar.gz
  local tmp
  tmp="$(mktemp -d)"
  if [ ! -s "$archive" ]; then
    echo "setup: fetching CGAL sample data (libcgal-demo)"
    (cd "$tmp" && apt-get download libcgal-demo >/dev/null 2>&1) || {
      as_root apt-get update -qq && (cd "$tmp" && apt-get download libcgal-demo >/dev/null); }
    dpkg -x "$tmp"/libcgal-demo_*.deb "$tmp/x"
    archive="$tmp/x/usr/share/doc/libcgal-dev/data.tar.gz"
  fi
  tar -xzf "$archive" -C "$tmp" "${wanted[@]}"
  for f in "${wanted[@]}"; do mv "$tmp/$f" "$samples_dir/"; done
  rm -rf "$tmp"
  echo "setup: samples in $samples_dir"
}

# build [TARGET...]: configure, then build the given targets (default: everything)
build() {
  local launcher=()
  command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  cmake -S "$here" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE="${HF_BUILD_TYPE:-Release}" \
        "${launcher[@]}" >/dev/null
  local targets=()
  [ "$#" -gt 0 ] && targets=(--target "$@")
  cmake --build "$build_dir" -j "$jobs" "${targets[@]}"
}

run_tests() {
  ctest --test-dir "$build_dir" --output-on-failure -j "$jobs" --timeout 900
}

# Only the readers' test programs, each compiling the few sources it needs (see CMakeLists.txt).
sanitize() {
  local dir="${HF_SANITIZE_BUILD_DIR:-$here/build-sanitize}"
  local launcher=()
  command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  cmake -S "$here" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DHF_SANITIZE_READER_TESTS=ON \
        "${launcher[@]}" >/dev/null
  cmake --build "$dir" -j "$jobs"
  ctest --test-dir "$dir" --output-on-failure -j "$jobs" --timeout 900
}

demo() {
  local out="$here/out/mannequin-devil"
  "$build_dir/src/head_features" auto "$samples_dir/mannequin-devil.off" -o "$out"
  echo "demo: outputs in $out"
}

case "${1:-test}" in
  deps) deps ;;
  samples) deps; samples ;;
  build) deps; build ;;
  test) deps; samples; build; run_tests ;;
  demo) deps; samples; build head_features; demo ;;
  sanitize) deps; samples; sanitize ;;
  fuzz) deps; packages=(clang-14 libfuzzer-14-dev); deps; "$here/tools/fuzz/run.sh" ;;
  *) echo "usage: $0 deps|samples|build|test|demo|sanitize|fuzz" >&2; exit 1 ;;
esac
