#!/usr/bin/env bash
# Packs naokick_lola for a NAO V6 (x86-64): the binary, the shared libraries it needs apart from
# glibc's own (bundled in lib/, found through run.sh's LD_LIBRARY_PATH), the URDF and
# config/lola.yaml, as one tarball. Prints the glibc version the bundle needs (the robot's must be
# at least that) and the Debian package version of every bundled library.
#   tools/lola_bundle.sh [BUILD_DIR [OUT.tar.gz]]      # defaults: build-robot, naokick_lola-x86_64.tar.gz
# Build first, lean (no MuJoCo, no LCM, no tests):
#   NAOKICK_BUILD_DIR=build-robot NAOKICK_CMAKE_ARGS="-DNAOKICK_BUILD_SIM=OFF -DNAOKICK_BUILD_LCM=OFF \
#     -DNAOKICK_BUILD_TESTS=OFF -DNAOKICK_BUILD_BENCHMARKS=OFF" tools/setup.sh
# On the robot: tar xzf naokick_lola-x86_64.tar.gz && naokick_lola/run.sh --kick --ball 0.17,-0.05 --target 2,0
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build-robot}
out=${2:-naokick_lola-x86_64.tar.gz}
bin="$build/lola/naokick_lola"
[ -x "$bin" ] || { echo "lola_bundle: $bin not built (see the header of $0)" >&2; exit 2; }
[ "$(uname -m)" = x86_64 ] || { echo "lola_bundle: this machine is $(uname -m); the NAO V6 is x86_64" >&2; exit 2; }

stage=$(mktemp -d)
trap 'rm -rf "$stage"' EXIT
root="$stage/naokick_lola"
mkdir -p "$root/bin" "$root/lib" "$root/share"
cp "$bin" "$root/bin/"
cp models/nao.urdf models/kick_distance.yaml config/lola.yaml "$root/share/"
# everything ldd resolves except glibc itself (libc, libm, libpthread, libdl, librt, the loader)
ldd "$bin" | awk '$3 ~ /^\// {print $3}' | while read -r lib; do
  case "$(basename "$lib")" in
    libc.so.*|libm.so.*|libpthread.so.*|libdl.so.*|librt.so.*|ld-linux*) ;;
    *) cp -L "$lib" "$root/lib/" ;;
  esac
done
cat >"$root/run.sh" <<'RUN'
#!/bin/sh
# naokick_lola with its bundled libraries, model, distance calibration (measured in kick_sim, not on
# a real NAO; give --distance-model F or none to replace it) and LoLA configuration; extra flags
# pass through.
here=$(cd "$(dirname "$0")" && pwd)
case " $* " in
  *" --distance-model"*) ;;
  *) set -- --distance-model "$here/share/kick_distance.yaml" "$@" ;;
esac
LD_LIBRARY_PATH="$here/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" exec "$here/bin/naokick_lola" \
  --urdf "$here/share/nao.urdf" --config "$here/share/lola.yaml" "$@"
RUN
chmod +x "$root/run.sh"
tar -C "$stage" -czf "$out" naokick_lola

need=$(objdump -T "$root/bin/naokick_lola" "$root"/lib/* 2>/dev/null | grep -o 'GLIBC_[0-9.]*' | sort -uV | tail -1)
echo "lola_bundle: $out ($(du -h "$out" | cut -f1)); needs ${need:-no versioned glibc} on the robot"
ldd "$bin" | awk '$3 ~ /^\// {print $3}' | while read -r lib; do
  [ -e "$root/lib/$(basename "$lib")" ] || continue
  real=$(readlink -f "$lib")
  pkg=$( (dpkg -S "$real" 2>/dev/null || dpkg -S "$lib" 2>/dev/null || dpkg -S "/usr$lib" 2>/dev/null) | head -1 | cut -d: -f1 || true)
  ver=$( [ -n "$pkg" ] && dpkg-query -W -f='${Version}' "$pkg" 2>/dev/null || echo "?")
  echo "  lib/$(basename "$lib")  ${pkg:-?} $ver"
done
