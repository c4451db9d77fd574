#!/usr/bin/env bash
# Watch the naokick LCM channels live: lcm-spy (Debian liblcm-java) with the generated Java types
# (build/bridge/naokick_lcm_types.jar, built from lcm/*.lcm) on its CLASSPATH, so NAOKICK_STATE,
# NAOKICK_REQUEST, NAOKICK_COMMAND and NAOKICK_STATUS are decoded field by field.
#   tools/lcm_spy.sh [--lcm-url=URL]        # default URL: udpm://239.255.76.67:7667?ttl=0
#   NAOKICK_BUILD_DIR=dir tools/lcm_spy.sh  # another build folder
# Needs a display (or Xvfb) and Java; the jar is built with the project when javac is present.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir="${NAOKICK_BUILD_DIR:-build}"
jar="$build_dir/bridge/naokick_lcm_types.jar"
if [ ! -f "$jar" ]; then
  echo "lcm_spy: $jar not found: build the project first (tools/setup.sh; needs default-jdk-headless)" >&2
  exit 2
fi
[ -f /usr/share/java/lcm.jar ] || { echo "lcm_spy: /usr/share/java/lcm.jar not found: apt-get install liblcm-java" >&2; exit 2; }
command -v java >/dev/null || { echo "lcm_spy: java not found: apt-get install default-jdk-headless" >&2; exit 2; }
url_args=("$@")
[ ${#url_args[@]} -gt 0 ] || url_args=("--lcm-url=udpm://239.255.76.67:7667?ttl=0")
# Debian's /usr/bin/lcm-spy sets its own -cp (CLASSPATH is ignored) and passes -Xincgc, which
# Java >= 9 refuses; so start lcm.spy.Spy the same way, with the types jar added. lcm-spy finds
# the types by scanning CLASSPATH and the class path.
export CLASSPATH="$(realpath "$jar")${CLASSPATH:+:$CLASSPATH}"
exec java -Djava.net.preferIPv4Stack=true -Xmx128m -ea \
  -cp "/usr/share/java/lcm.jar:/usr/share/java/jchart2d.jar:$CLASSPATH" lcm.spy.Spy "${url_args[@]}"
