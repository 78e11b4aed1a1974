#!/usr/bin/python3
"""An rviz window on a running deployment: librviz (the library the rviz program is, through its
Python bindings, Debian package python3-rviz) loads an rviz config as `rviz -d CONFIG` does and
shows it. Once the ROS time (sim time) is --after_s past the first it saw, it writes OUT/status.json (every status
row of the Displays panel: "Global Status" and each display's "Status", with their messages, and
where the 3-D view is on the screen), takes a screenshot of the screen (OUT/view.png, ImageMagick's
import), switches every display but the one named --only off, takes OUT/view_only.png, and quits.
Exit 1 when the ROS time does not get there within --timeout_s (status.json says so).
Usage: rviz_view.py --config FILE --after_s T --only DISPLAY_NAME --out DIR [--timeout_s S]"""
import argparse
import json
import os
import subprocess
import sys
import time

from python_qt_binding.QtCore import QPoint, QTimer
from python_qt_binding.QtWidgets import QApplication, QWidget
from rviz import bindings as rviz


def statuses(prop, owner=None):
    """Every status list below prop ("Global Status: Ok", a display's "Status: Warn"): the display
    it belongs to (the row below the root), its level and its rows (name: message)."""
    found = []
    for i in range(prop.numChildren()):
        child = prop.childAt(i)
        head, _, level = child.getName().partition(": ")
        if head in ("Status", "Global Status") and level:
            rows = {child.childAt(j).getName(): str(child.childAt(j).getValue()) for j in range(child.numChildren())}
            found.append({"display": owner or head, "level": level, "rows": rows})
        else:
            found += statuses(child, owner or child.getName())
    return found


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--config", required=True)
    ap.add_argument("--after_s", type=float, required=True)
    ap.add_argument("--only", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--timeout_s", type=float, default=60.0)
    args = ap.parse_args()

    app = QApplication(sys.argv)
    frame = rviz.VisualizationFrame()
    frame.setSplashPath("")
    frame.initialize(args.config)  # as `rviz -d CONFIG` does (rviz's VisualizerApp)
    frame.show()
    manager = frame.getManager()
    root = manager.getRootDisplayGroup()
    deadline = time.monotonic() + args.timeout_s
    result = {"config": args.config, "exit": 1}
    first = []  # the first non-zero ROS time (sim time is 0 until /clock arrives)

    def shoot(name):
        subprocess.run(["import", "-window", "root", os.path.join(args.out, name)], check=True, timeout=30)

    def finish():
        with open(os.path.join(args.out, "status.json"), "w") as f:
            json.dump(result, f, indent=1)
        app.exit(result["exit"])

    def only_shot():
        shoot("view_only.png")
        result["exit"] = 0
        finish()

    def poll():
        now = float(manager.getROSTime())
        result["ros_time_s"] = now
        if now > 0 and not first:
            first.append(now)
            result["first_ros_time_s"] = now
        if not first or now < first[0] + args.after_s:
            if time.monotonic() > deadline:
                result["error"] = "ROS time %.2f s not %.1f s past its first (%s) within %.0f s" % (
                    now, args.after_s, first[0] if first else "none", args.timeout_s)
                shoot("view.png")
                finish()
            return
        timer.stop()
        result["statuses"] = statuses(root)
        result["displays"] = [root.getDisplayAt(i).getName() for i in range(root.numDisplays())]
        panel = [w for w in frame.findChildren(QWidget) if w.metaObject().className() == "rviz::RenderPanel"]
        corner = panel[0].mapToGlobal(QPoint(0, 0))
        result["view"] = {"x": corner.x(), "y": corner.y(), "width": panel[0].width(), "height": panel[0].height()}
        shoot("view.png")
        if args.only not in result["displays"]:
            result["error"] = "no display named %r" % args.only
            finish()
            return
        for i in range(root.numDisplays()):
            root.getDisplayAt(i).setEnabled(root.getDisplayAt(i).getName() == args.only)
        QTimer.singleShot(1500, only_shot)  # a few frames at the config's frame rate

    timer = QTimer()
    timer.timeout.connect(poll)
    timer.start(100)
    return app.exec_()


if __name__ == "__main__":
    sys.exit(main())
