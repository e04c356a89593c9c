#!/usr/bin/env bash
# DSCSeg setup, build and run on a Debian 12 machine.
#   bash Utilities/dscseg.sh demo   install missing packages, build, run the main job on a phantom
#   bash Utilities/dscseg.sh test   install missing packages, build, run every test through CTest
#   bash Utilities/dscseg.sh sanitize  the suite under AddressSanitizer + UBSan (build-sanitize/),
#                                   and the fuzz targets for DSCSEG_FUZZ_SECONDS each (build-fuzz/)
# Idempotent: packages are installed only when dpkg-query reports them missing (that
# needs root), and the build in build/ is incremental (CMake + ccache).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${DSCSEG_BUILD_DIR:-${ROOT}/build}"
OUT="${DSCSEG_OUT_DIR:-${ROOT}/out}"
JOBS="$(nproc 2>/dev/null || echo 2)"

PACKAGES=(
  libinsighttoolkit5-dev libvtk9-dev libeigen3-dev libtet1.5-dev libtclap-dev
  pybind11-dev python3-dev python3-numpy python3-meshio python3-vtk9
  ccache cmake g++ libgtest-dev zlib1g-dev
)

log() { echo "dscseg.sh: $*"; }

install_packages() {
  local missing=() p
  for p in "${PACKAGES[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$p")
    fi
  done
  if [ "${#missing[@]}" -eq 0 ]; then
    log "all Debian packages present"
    return
  fi
  log "installing missing packages: ${missing[*]}"
  if [ "$(id -u)" -ne 0 ]; then
    echo "dscseg.sh: error: packages missing (${missing[*]}); run as root or install them" >&2
    exit 1
  fi
  apt-get update
  DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "${missing[@]}"
}

configure() {
  cmake -S "${ROOT}" -B "${BUILD}" -DCMAKE_BUILD_TYPE=Release
}

demo() {
  install_packages
  configure
  cmake --build "${BUILD}" -j"${JOBS}" --target DSCPhantom DSCSegmentation
  mkdir -p "${OUT}"
  "${BUILD}/bin/DSCPhantom" "${OUT}/phantom.nrrd" "${OUT}/phantom_labels.nrrd" --noise-variance 0.002 --blur 0.7
  "${BUILD}/bin/DSCSegmentation" "${OUT}/phantom.nrrd" "${OUT}/phantom.vtu" \
    --labelmap "${OUT}/phantom_segmentation.nrrd" --stats "${OUT}/phantom_stats.json" \
    --preview "${OUT}/phantom_preview.png"
  log "wrote ${OUT}/phantom.vtu (open in 3D Slicer or ParaView), ${OUT}/phantom_preview.png (a picture to check it)," \
    "${OUT}/phantom_segmentation.nrrd and ${OUT}/phantom_stats.json"
}

# A checking build: GCC's ASan and UBSan over the whole tree (every error fatal), then
# the libFuzzer targets, which need a tree of their own (coverage hooks in every object).
sanitize() {
  PACKAGES+=(libclang-rt-14-dev)
  install_packages
  local san="${DSCSEG_SANITIZE_BUILD_DIR:-${ROOT}/build-sanitize}" fuzz="${DSCSEG_FUZZ_BUILD_DIR:-${ROOT}/build-fuzz}"
  local common=(-DCMAKE_BUILD_TYPE=Release -DDSCSEG_SANITIZE=address,undefined -DDSCSEG_BUILD_BENCHMARKS=OFF)
  cmake -S "${ROOT}" -B "${san}" "${common[@]}"
  cmake --build "${san}" -j"${JOBS}"
  # Leak checking stays off: ITK's and VTK's singletons live until exit by design.
  ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
    ctest --test-dir "${san}" --output-on-failure -j"${JOBS}"
  cmake -S "${ROOT}" -B "${fuzz}" "${common[@]}" -DDSCSEG_BUILD_FUZZERS=ON \
    -DDSCSEG_FUZZ_SECONDS="${DSCSEG_FUZZ_SECONDS:-60}"
  cmake --build "${fuzz}" -j"${JOBS}" --target ImageReaderFuzzer MeshOperationsFuzzer
  ASAN_OPTIONS=detect_leaks=0 ctest --test-dir "${fuzz}" --output-on-failure -R '^Fuzz'
}

run_tests() {
  PACKAGES+=(snakemake slurm-wlm munge)  # the cluster path's tests (DSCBatchTest)
  install_packages
  configure
  cmake --build "${BUILD}" -j"${JOBS}"
  ctest --test-dir "${BUILD}" --output-on-failure -j"${JOBS}"
}

case "${1:-}" in
  demo) demo ;;
  test) run_tests ;;
  sanitize) sanitize ;;
  *)
    echo "usage: bash Utilities/dscseg.sh demo|test|sanitize" >&2
    exit 2
    ;;
esac
