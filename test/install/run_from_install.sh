#!/usr/bin/env bash
# The install space on its own: installs the build (as `catkin_make install` does: cmake --install,
# here with DESTDIR into a fresh folder) and runs it in a mount namespace where the source and build
# trees are hidden under empty tmpfs mounts and the fresh folder is mounted at the install prefix
# (catkin's install-space CMake config names its library folder by the configured prefix), with an
# environment that sources only the install space's setup.sh. Checks: rospack finds the installed share; pds_compare with plots
# (the plot script found at run time) on the installed sample drops; pds_sim; print_error_fall.py;
# a short recorded deployment launched from the install space ends by itself, cleanly, with a bag;
# and a package of our own builds and runs against the exported libraries and headers.
# Usage: run_from_install.sh SOURCE_DIR BUILD_DIR [WORK_DIR]  (default: a new folder in /tmp,
# removed when the checks pass)
set -euo pipefail
# Hiding the trees takes a private mount namespace: root.
if ! unshare -m --propagation private true 2> /dev/null; then
  echo "SKIP: cannot make a mount namespace here (unshare -m needs root)"
  exit 77
fi
src=$(cd "$1" && pwd) build=$(cd "$2" && pwd) work=${3:-}
if [ -z "$work" ]; then
  work=$(mktemp -d /tmp/pds_install_space.XXXXXX)
  trap 'status=$?; if [ $status -eq 0 ]; then rm -rf "$work"; else echo "kept $work" >&2; fi' EXIT
else
  rm -rf "$work"
  mkdir -p "$work"
  work=$(cd "$work" && pwd)
fi
case "$work" in "$src"/*|"$build"/*) echo "WORK_DIR must be outside the source and build trees" >&2; exit 2;; esac

prefix=$(sed -n 's/^CMAKE_INSTALL_PREFIX:PATH=//p' "$build/CMakeCache.txt")
DESTDIR="$work/destdir" cmake --install "$build" > "$work/install.log"
mv "$work/destdir$prefix" "$work/install"
rm -rf "$work/destdir"

# A consumer package's source, for the exported-libraries check.
mkdir -p "$work/consumer"
cat > "$work/consumer/CMakeLists.txt" <<'CM'
cmake_minimum_required(VERSION 3.16)
project(pds_consumer CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(catkin REQUIRED COMPONENTS pds)
add_executable(atmosphere main.cpp)
target_include_directories(atmosphere PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(atmosphere ${catkin_LIBRARIES})
CM
cat > "$work/consumer/main.cpp" <<'CPP'
// Links the exported core: loads an installed scenario and runs its drop for 2 s.
#include <iomanip>
#include <iostream>
#include "pds_dynamics/scenario.hpp"
#include "pds_dynamics/simulator.hpp"
int main(int argc, char** argv) {
  pds::dynamics::Scenario sc = pds::dynamics::loadScenario(argv[1]);
  sc.duration_s = 2.0;
  pds::dynamics::Simulator sim(sc);
  pds::dynamics::ModelSnapshot s = sim.start();
  while (!sim.done()) s = sim.step();
  std::cout << std::fixed << std::setprecision(3) << "t_end_s " << s.t_s << "\n";
  return argc == 2 ? 0 : 1;
}
CPP

cat > "$work/inside.sh" <<'IN'
set -euo pipefail
work=$1 src=$2 build=$3 install=$4
fail() { echo "FAIL: $*" >&2; exit 1; }
test ! -e "$src/package.xml" || fail "the source tree is still reachable"
test ! -e "$build/CMakeCache.txt" || fail "the build tree is still reachable"
set +u; . "$install/setup.sh"; set -u
share=$(rospack find pds)
test "$share" = "$install/share/pds" || fail "rospack find pds gave '$share', not the install space"
bin=$install/lib/pds
for exe in pds_sim pds_compare pds_fit pds_diagnose pds_sweep pds_dynamics pds_staging pds_aero pds_replay \
           pds_record_to_bag pds_bag_to_record pds_bag_recorder pds_flight_checker run_checker.py plot_comparison.py plot_fit.py plot_sweep.py print_error_fall.py; do
  test -x "$bin/$exe" || fail "$bin/$exe is not installed"
done
for f in launch/deployment.launch launch/replay.launch launch/pds_nodes.launch config/v132.yaml config/v132_aero.yaml \
         config/rviz/pds.rviz test/data/shared_records/p3d5_like.csv msg/PdsState.msg; do
  test -f "$share/$f" || fail "$share/$f is not installed"
done

# A tool with plots, from the install space, on the installed sample drop.
"$bin/pds_compare" --model "$share/config/p3d5_like.yaml" --flight "$share/test/data/shared_records/p3d5_like" \
  --out "$work/compare" > "$work/compare.log" 2>&1 || { cat "$work/compare.log"; fail "pds_compare failed"; }
test -s "$work/compare/report.html" || fail "no report.html"
test -s "$work/compare/comparison.json" || fail "no comparison.json"
pngs=$(find "$work/compare/plots" -name '*.png' -size +1k | wc -l)
test "$pngs" -gt 0 || fail "no plots in $work/compare/plots"
/usr/bin/python3 -c "import json,sys; json.load(open(sys.argv[1]))" "$work/compare/comparison.json"

cat > "$work/short.yaml" <<YAML
format: pds-scenario/1
base: $share/config/p3d5_like.yaml
name: short_install
duration_s: 8.0
YAML
"$bin/pds_sim" "$work/short.yaml" --out "$work/sim" --name drop > "$work/sim.log" 2>&1 || { cat "$work/sim.log"; fail "pds_sim failed"; }
test -s "$work/sim/drop.csv" || fail "pds_sim wrote no drop.csv"

# A sweep with its report (plot_sweep.py found beside pds_sweep).
cat > "$work/study.yaml" <<YAML
format: pds-study/1
name: install_check
description: two runs
duration_s: 5
grid:
  initial.pitch_deg: {from: 0, to: 2, steps: 2}
YAML
"$bin/pds_sweep" --model "$share/config/p3d5_like.yaml" --study "$work/study.yaml" --out "$work/sweep" --quiet \
  > "$work/sweep.log" 2>&1 || { cat "$work/sweep.log"; fail "pds_sweep failed"; }
test "$(find "$work/sweep/plots" -name '*.png' -size +1k | wc -l)" -gt 0 || fail "pds_sweep drew no plots"
"$bin/pds_record_to_bag" "$work/sim/drop" "$work/sim.bag" > /dev/null || fail "pds_record_to_bag failed"
test -s "$work/sim.bag" || fail "pds_record_to_bag wrote no bag"
# The main job from the install space: compare, diagnose in rounds, compare again on the installed
# bundled flights (what scripts/run_main.sh runs in the source tree).
"$bin/diagnose_flights.sh" --model "$share/config/v132.yaml" --out "$work/main" \
  --flight "$share/data/synthetic/p3d5_like_flight" --flight "$share/data/synthetic/p3d3_like_flight" \
  > "$work/main.log" 2>&1 || { tail -30 "$work/main.log"; fail "the main job failed"; }
for page in compare_before/index.html diagnosis/index.html diagnosis/overlay.yaml compare_after/index.html; do
  test -s "$work/main/$page" || fail "the main job wrote no $page"
done
grep -q "weighted error (cost) over all flights: before" "$work/main.log" \
  || { tail -20 "$work/main.log"; fail "the main job printed no error fall"; }
/usr/bin/python3 - "$work/main/compare_after/comparison.json" <<'PY' || fail "the main job: the error did not fall on every flight"
import json, sys
for f in json.load(open(sys.argv[1]))["flights"]:
    before, after = f["models"][0]["cost"], f["models"][1]["cost"]
    print("main job from the install space: %s cost %.4g -> %.4g" % (f["name"], before, after))
    assert after < before, f["name"]
PY

# A recorded deployment from the install space: ends by itself and cleanly, with a whole bag.
export ROS_HOME=$work/ros_home ROS_HOSTNAME=localhost
mkdir -p "$ROS_HOME"
port=$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("localhost", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI=http://localhost:$port
code=0
timeout 120 roslaunch -p "$port" pds deployment.launch scenario:="$work/short.yaml" record:=true bag:="$work/drop.bag" \
  > "$work/roslaunch.log" 2>&1 || code=$?
test "$code" -eq 0 || { tail -30 "$work/roslaunch.log"; fail "roslaunch exited $code"; }
test -f "$work/drop.bag" || { tail -30 "$work/roslaunch.log"; fail "no bag"; }
! grep -q "has died" "$work/roslaunch.log" || { grep -n "has died" "$work/roslaunch.log"; fail "a clean end reported as a death"; }
"$bin/pds_bag_to_record" "$work/drop.bag" --namespace /pds --out "$work/from_bag" --name drop > /dev/null
test -s "$work/from_bag/drop.csv" || fail "the bag did not convert"
# The replay alone (pds_replay drives /clock), recorded.
code=0
timeout 120 roslaunch -p "$port" pds replay.launch flight:="$share/test/data/shared_records/p3d3_like" record:=true \
  bag:="$work/replay.bag" > "$work/replay.log" 2>&1 || code=$?
test "$code" -eq 0 -a -f "$work/replay.bag" || { tail -30 "$work/replay.log"; fail "replay.launch: exit $code, bag?"; }

# The flight checker in a rostest of a user's own (the bound is loose: this checks it runs here).
cat > "$work/flight_cost.test" <<XML
<launch>
  <param name="/use_sim_time" value="true"/>
  <include file="$share/launch/pds_nodes.launch">
    <arg name="scenario" value="$work/short.yaml"/>
    <arg name="required" value="false"/>
  </include>
  <rosparam param="/pds/dynamics/wait_for_subscribers">[state, record_meta]</rosparam>
  <param name="/pds/dynamics/exit_at_end" value="false"/>
  <test test-name="flight_cost" pkg="pds" type="pds_flight_checker" time-limit="120">
    <param name="flight" value="$share/test/data/shared_records/p3d5_like"/>
    <param name="max_cost" value="1.0e9"/>
    <param name="out" value="$work/flight_cost"/>
  </test>
</launch>
XML
timeout 150 rostest --package=pds --pkgdir="$share" "$work/flight_cost.test" > "$work/flight_cost.log" 2>&1 \
  || { tail -30 "$work/flight_cost.log"; fail "the flight checker's rostest failed from the install space"; }
test -s "$work/flight_cost/cost.txt" || fail "pds_flight_checker wrote no cost.txt"

# A package of our own against the exported libraries and headers.
cmake -S "$work/consumer" -B "$work/consumer_build" -DCMAKE_BUILD_TYPE=Release > "$work/consumer.log" 2>&1 \
  || { cat "$work/consumer.log"; fail "the consumer package does not configure"; }
cmake --build "$work/consumer_build" -j 2 >> "$work/consumer.log" 2>&1 || { tail -30 "$work/consumer.log"; fail "the consumer does not build"; }
out=$("$work/consumer_build/atmosphere" "$share/config/p3d5_like.yaml" 2>&1) || fail "the consumer failed: $out"
test "$out" = "t_end_s 106.000" || fail "the consumer's drop: $out"
echo "install space: $(find "$install" -type f | wc -l) files; pds_compare wrote $pngs plots; launch ended cleanly"
IN

# Hide the source and build trees (root: a private mount namespace) and clear the environment.
env -i PATH=/usr/bin:/bin HOME="$work" LANG=C.UTF-8 \
  unshare -m --propagation private bash -c '
    mount -t tmpfs none "$2" && { [ ! -d "$3" ] || mount -t tmpfs none "$3"; } &&
    mkdir -p "$4" && mount --bind "$1/install" "$4" && exec bash "$1/inside.sh" "$1" "$2" "$3" "$4"' \
  _ "$work" "$src" "$build" "$prefix"
