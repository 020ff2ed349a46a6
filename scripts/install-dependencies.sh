#!/usr/bin/env bash
# Installs the Debian packages the build, the tests and the benchmark need
# (libtbb-dev: distance_matrix() and --batch-sources on every core),
# and those of scripts/build-docs.sh (doxygen, graphviz, bibtex from
# texlive-binaries), scripts/render-distance-field.py (python3-matplotlib) and
# the Python module and its tests (python3-dev, pybind11-dev, python3-numpy,
# python3-pytest), and scripts/ci/fuzz.sh (clang-14, libclang-rt-14-dev:
# libFuzzer and the sanitizers' runtimes).
set -euo pipefail
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; fi
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends \
  g++ cmake make ccache libcgal-dev libcgal-demo libboost-dev libeigen3-dev \
  libgtest-dev libgmp-dev libmpfr-dev libtbb-dev \
  doxygen graphviz texlive-binaries python3-matplotlib \
  python3-dev pybind11-dev python3-numpy python3-pytest \
  clang-14 libclang-rt-14-dev >/dev/null
