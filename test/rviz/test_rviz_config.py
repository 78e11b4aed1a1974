#!/usr/bin/python3
"""The shipped rviz config, looked at on a live deployment (issue 17). Real processes throughout:
Xvfb (a display of its own), roslaunch on a master of its own (test/rviz/rviz_view.launch: the
short p3d5 scenario with the p3d5_like drop replayed, started once rviz has subscribed), and an rviz
window (rviz_view.py, librviz) on the config `roslaunch pds deployment.launch rviz:=true` passes to
rviz. After a few seconds of sim time it must hold that:

- the launch names a config that exists, and rviz loads it;
- every status row of the Displays panel is Ok: the fixed frame exists, each display's topic has
  messages and its frames transform (a display class rviz does not know is an error row too);
- rviz logs no warning or error;
- the screenshot of the 3-D view is not one colour, and shows the canopy and the vehicle: pixels of
  the colours the markers on /pds/markers have (as `rostopic echo` prints one), both in the view as
  shipped and with every display but the markers switched off (then nothing else can have drawn
  them: the frames' and odometry axes are blue too);
- the launch ends by itself (exit 0, no process death) and no process of the run is left.

The screenshots, rviz's status rows and the logs stay in WORK_DIR.
Usage: test_rviz_config.py --source SOURCE_DIR --work WORK_DIR (the devel space sourced)."""
import argparse
import json
import os
import re
import signal
import subprocess
import sys
import time

import matplotlib
matplotlib.use("Agg")
import matplotlib.colors  # noqa: E402
import matplotlib.image  # noqa: E402
import numpy  # noqa: E402
import rosgraph  # noqa: E402
import yaml  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "rostest"))
from ros_process_support import free_port  # noqa: E402

SCREEN = "1600x1000x24"  # holds the config's 1280 x 800 window at (0, 0)
AFTER_S = 6.0  # sim time into the drop the screenshot is taken at (stage 2 inflating)
# A marker's pixels: its hue within this many degrees, at least half its saturation (rviz shades
# faces and blends the 0.9 alpha with the background, which keeps the hue).
HUE_TOL_DEG = 12.0
# "Shows the marker": at least a 10 x 10 pixel patch of its colour.
MIN_MARKER_PX = 100
# "Not one colour": this share of the view's pixels has the background colour at most.
BACKGROUND_SHARE = 0.995


def start_xvfb(log):
    """Xvfb on the first free display (it writes the number it took to -displayfd)."""
    r, w = os.pipe()
    proc = subprocess.Popen(["Xvfb", "-displayfd", str(w), "-screen", "0", SCREEN, "-nolisten", "tcp"],
                            pass_fds=[w], stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
    os.close(w)
    with os.fdopen(r) as f:
        number = f.readline().strip()
    if not number:
        raise RuntimeError("Xvfb did not start (see its log)")
    return proc, ":" + number


def stop(proc, sig=signal.SIGINT, wait_s=20):
    """End a process we started in a session of its own (and its process group), politely first."""
    if proc is None or proc.poll() is not None:
        return
    try:
        os.killpg(proc.pid, sig)
        proc.wait(timeout=wait_s)
    except (subprocess.TimeoutExpired, ProcessLookupError):
        try:
            os.killpg(proc.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        proc.wait()


def processes_with(env_entry):
    """Pids of processes (not this one) whose environment holds env_entry (b'KEY=value')."""
    found = []
    for pid in os.listdir("/proc"):
        if not pid.isdigit() or int(pid) == os.getpid():
            continue
        try:
            with open("/proc/%s/environ" % pid, "rb") as f:
                if env_entry in f.read().split(b"\0"):
                    found.append(int(pid))
        except OSError:
            pass
    return found


def wait_for_param(master_uri, name, timeout_s):
    master = rosgraph.Master("/rviz_config_test", master_uri=master_uri)
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        try:
            return master.getParam(name)
        except Exception:  # master not up yet, or the launch has not set it yet
            time.sleep(0.2)
    raise RuntimeError("the launch did not set %s within %.0f s" % (name, timeout_s))


def marker_colours(echo_out):
    """Colour of each CUBE marker (the canopy, the vehicle) in one `rostopic echo` of a MarkerArray."""
    msg = yaml.safe_load(echo_out.split("\n---")[0])
    cube = 1  # visualization_msgs/Marker.CUBE
    return {"%s/%d" % (m["ns"], m["id"]): (m["color"]["r"], m["color"]["g"], m["color"]["b"])
            for m in msg["markers"] if m["type"] == cube}


def view_pixels(png, view):
    img = matplotlib.image.imread(png)[:, :, :3]
    h, w = img.shape[:2]
    x0, y0 = max(view["x"], 0), max(view["y"], 0)
    x1, y1 = min(view["x"] + view["width"], w), min(view["y"] + view["height"], h)
    return img[y0:y1, x0:x1].reshape(-1, 3)


def colour_count(pixels, rgb):
    hsv = matplotlib.colors.rgb_to_hsv(pixels)
    ref = matplotlib.colors.rgb_to_hsv(numpy.array([rgb], dtype=float))[0]
    dhue = numpy.abs(hsv[:, 0] - ref[0]) * 360.0
    dhue = numpy.minimum(dhue, 360.0 - dhue)
    return int(numpy.count_nonzero((dhue <= HUE_TOL_DEG) & (hsv[:, 1] >= 0.5 * ref[1]) & (hsv[:, 2] >= 0.15)))


def wait(proc, timeout_s, what, failures):
    """proc's exit code, or None (and a failure) when it has not ended within timeout_s."""
    try:
        return proc.wait(timeout=timeout_s)
    except subprocess.TimeoutExpired:
        failures.append("%s did not end within %.0f s" % (what, timeout_s))
        return None


def run(source, work, env, failures):
    """Xvfb, the launch, a marker echo and the rviz window; what the checks need (None: not got)."""
    out = {"config_path": None, "view": None, "echo": None, "launch": None}
    procs = []
    logs = {name: open(os.path.join(work, name + ".log"), "w") for name in ("xvfb", "roslaunch", "markers", "rviz")}
    try:
        xvfb, env["DISPLAY"] = start_xvfb(logs["xvfb"])
        procs.append(xvfb)
        # Which config the launch gives rviz (in parallel: roslaunch takes seconds to start).
        args_proc = subprocess.Popen(["roslaunch", "--args", "/rviz", "pds", "deployment.launch", "rviz:=true"],
                                     env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        launch = subprocess.Popen(["roslaunch", "-p", env["ROS_MASTER_URI"].rsplit(":", 1)[1],
                                   os.path.join(source, "test/rviz/rviz_view.launch"),
                                   "flight:=" + os.path.join(source, "test/data/shared_records/p3d5_like")],
                                  env=env, stdout=logs["roslaunch"], stderr=subprocess.STDOUT, start_new_session=True)
        procs.append(launch)
        rviz_args, _ = args_proc.communicate(timeout=60)
        match = re.search(r"\s-d\s+(\S+)", rviz_args)
        if args_proc.returncode != 0 or not match or not os.path.isfile(match.group(1)):
            raise RuntimeError("deployment.launch rviz:=true names no config file rviz can load:\n" + rviz_args)
        out["config_path"] = match.group(1)
        with open(out["config_path"]) as f:
            out["config"] = yaml.safe_load(f)
        markers = [d for d in out["config"]["Visualization Manager"]["Displays"] if d["Class"] == "rviz/MarkerArray"]
        if len(markers) != 1:
            raise RuntimeError("%s: expected one rviz/MarkerArray display, found %d" % (out["config_path"], len(markers)))
        out["marker_topic"] = markers[0]["Marker Topic"]
        # rviz must start with sim time: after the launch has set /use_sim_time.
        if wait_for_param(env["ROS_MASTER_URI"], "/use_sim_time", 60) is not True:
            raise RuntimeError("the launch does not set /use_sim_time")
        echo = subprocess.Popen(["rostopic", "echo", "-n", "1", out["marker_topic"]], env=env, stdout=logs["markers"],
                                stderr=subprocess.STDOUT, start_new_session=True)
        procs.append(echo)
        view = subprocess.Popen(["/usr/bin/python3", os.path.join(source, "test/rviz/rviz_view.py"),
                                 "--config", out["config_path"], "--after_s", str(AFTER_S), "--only", markers[0]["Name"],
                                 "--out", work, "--timeout_s", "120"],
                                env=env, stdout=logs["rviz"], stderr=subprocess.STDOUT, start_new_session=True)
        procs.append(view)
        out["view"] = wait(view, 150, "the rviz window", failures)
        out["echo"] = wait(echo, 20, "rostopic echo -n 1 " + out["marker_topic"], failures)
        out["launch"] = wait(launch, 60, "the launch", failures)
    except (RuntimeError, subprocess.TimeoutExpired) as e:
        failures.append(str(e))
    finally:
        for proc in reversed(procs):
            stop(proc, signal.SIGTERM if proc is procs[0] else signal.SIGINT)
        for f in logs.values():
            f.close()
    return out


def check_view(work, out, failures):
    """rviz's status rows, its log and the screenshots."""
    status_file = os.path.join(work, "status.json")
    status = json.load(open(status_file)) if os.path.exists(status_file) else {}
    if out["view"] != 0:
        failures.append("rviz window: exit %s, %s" % (out["view"], status.get("error", "no status.json")))
    with open(os.path.join(work, "rviz.log")) as f:
        logged = [line for line in f if re.search(r"\[ ?(WARN|ERROR|FATAL)\]", line)]
    if logged:
        failures.append("rviz logged:\n" + "".join(logged))
    if out["view"] != 0:
        return
    not_ok = [s for s in status["statuses"] if s["level"] != "Ok"]
    if not status["statuses"] or not_ok:
        failures.append("Displays panel rows not Ok (%s):\n%s" % (out["config_path"], json.dumps(not_ok, indent=1)))
    shot = view_pixels(os.path.join(work, "view.png"), status["view"])
    only = view_pixels(os.path.join(work, "view_only.png"), status["view"])
    background = [int(c) / 255.0 for c in
                  out["config"]["Visualization Manager"]["Global Options"]["Background Color"].split(";")]
    share = numpy.count_nonzero(numpy.all(numpy.abs(shot - background) < 2.0 / 255, axis=1)) / len(shot)
    print("3-D view: %d pixels, %.1f %% background colour" % (len(shot), 100 * share))
    if share > BACKGROUND_SHARE:
        failures.append("the 3-D view is blank: %.2f %% of it is the background colour" % (100 * share))
    if out["echo"] != 0:
        return
    with open(os.path.join(work, "markers.log")) as f:
        echo_out = f.read()
    colours = marker_colours(echo_out)
    if len(colours) < 2:
        failures.append("expected the canopy and vehicle boxes on %s:\n%s" % (out["marker_topic"], echo_out))
    for name, rgb in sorted(colours.items()):
        n, n_only = colour_count(shot, rgb), colour_count(only, rgb)
        print("marker %s colour %s: %d pixels, %d with the marker display alone" % (name, rgb, n, n_only))
        if min(n, n_only) < MIN_MARKER_PX:
            failures.append("marker %s (colour %s) not seen in the 3-D view: %d pixels (%d with the "
                            "marker display alone)" % (name, rgb, n, n_only))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--source", required=True)
    ap.add_argument("--work", required=True)
    args = ap.parse_args()
    master_uri = "http://localhost:%d" % free_port()
    env = dict(os.environ, ROS_MASTER_URI=master_uri, ROS_HOSTNAME="localhost", LIBGL_ALWAYS_SOFTWARE="1")
    env.setdefault("ROS_HOME", os.path.join(args.work, "ros_home"))
    failures = []
    t0 = time.monotonic()
    out = run(args.source, args.work, env, failures)
    print("run took %.0f s" % (time.monotonic() - t0))
    left = processes_with(("ROS_MASTER_URI=" + master_uri).encode())
    if left:
        failures.append("processes of the run left behind: %s" % left)
    if out["view"] is not None:
        check_view(args.work, out, failures)
    if out["launch"] is not None:
        with open(os.path.join(args.work, "roslaunch.log")) as f:
            launch_log = f.read()
        if out["launch"] != 0 or "has died" in launch_log or "run complete: ending the launch" not in launch_log:
            failures.append("the launch did not end cleanly by itself (exit %s):\n%s" % (out["launch"], launch_log[-3000:]))
    print("artefacts: %s (view.png, view_only.png, status.json, *.log)" % args.work)
    if failures:
        print("FAIL:\n" + "\n\n".join(failures))
        return 1
    print("rviz config: every status Ok, canopy and vehicle in view, clean end")
    return 0


if __name__ == "__main__":
    sys.exit(main())
