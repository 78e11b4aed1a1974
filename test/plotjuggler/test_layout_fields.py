#!/usr/bin/python3
"""The PlotJuggler layout's curves name fields that exist (issue 17): every <curve name> of
config/plotjuggler_pds.xml is TOPIC/FIELD/SUBFIELD... with TOPIC one of the layout's subscribed
topics, and the field path, walked through the message classes genpy generated in the devel space
(the .msg files as built), ends on a number (a plottable scalar: not a message, array or string).
Every subscribed topic has a curve. So a renamed or removed field, or a curve on a sub-message,
fails here. The type of each topic is TOPIC_TYPES (the nodes' advertise calls); that the live topics
have them, and the paths resolve there, is test/rostest/plot_fields.test.
The checker is first run on layouts made to fail (a renamed field, a sub-message, an unknown
topic): it must report each.
Usage: test_layout_fields.py --layout FILE --msg-python DEVEL_PYTHON_DIR"""
import argparse
import importlib
import sys
import xml.etree.ElementTree as ET

TOPIC_TYPES = {
    "/pds/state": "pds/PdsState",  # pds_dynamics (drop_publisher_ros.cpp)
    "/pds/staging/status": "pds/StagingStatus",  # pds_staging (staging_ros.cpp)
    "/flight/state": "pds/PdsState",  # pds_replay (replay_ros.cpp)
    "/flight/derived": "pds/FlightDerived",  # pds_replay
}
NUMBERS = {"bool", "byte", "char", "int8", "uint8", "int16", "uint16", "int32", "uint32", "int64", "uint64",
           "float32", "float64"}


def message_class(type_name):
    package, name = type_name.split("/")
    return getattr(importlib.import_module(package + ".msg"), name)


def field_type(type_name, fields):
    """The type a field path ends on in type_name, or an error naming the first missing part."""
    for i, part in enumerate(fields):
        if type_name in NUMBERS or "[" in type_name or type_name in ("string", "time", "duration"):
            return None, "%s is a %s, it has no field %r" % ("/".join(fields[:i]), type_name, part)
        cls = message_class(type_name)
        if part not in cls.__slots__:
            return None, "%s has no field %r (fields: %s)" % (cls._type, part, ", ".join(cls.__slots__))
        type_name = cls._slot_types[cls.__slots__.index(part)]
        if type_name == "Header":
            type_name = "std_msgs/Header"
    return type_name, None


def layout_errors(root):
    """Every problem with the layout's curves, one line each."""
    errors = []
    plugins = root.findall("./Plugins/plugin[@ID='ROS Topic Subscriber']/selected_topics")
    if len(plugins) != 1:
        return ["no ROS Topic Subscriber plugin with selected_topics"]
    subscribed = [t for t in plugins[0].get("value", "").split(";") if t]
    curves = [c.get("name", "") for c in root.iter("curve")]
    if not curves:
        errors.append("the layout has no curves")
    for topic in subscribed:
        if topic not in TOPIC_TYPES:
            errors.append("subscribed topic %s: not a pds topic this test knows" % topic)
        elif not any(c.startswith(topic + "/") for c in curves):
            errors.append("subscribed topic %s: no curve plots it" % topic)
    for curve in curves:
        topic = max((t for t in subscribed if curve.startswith(t + "/")), key=len, default=None)
        if topic is None or topic not in TOPIC_TYPES:
            errors.append("curve %s: on no subscribed pds topic" % curve)
            continue
        fields = curve[len(topic) + 1:].split("/")
        end, error = field_type(TOPIC_TYPES[topic], fields)
        if error:
            errors.append("curve %s: %s" % (curve, error))
        elif end not in NUMBERS:
            errors.append("curve %s: ends on a %s, not a number" % (curve, end))
    return errors


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--layout", required=True)
    ap.add_argument("--msg-python", required=True, help="the devel space's Python directory (pds.msg)")
    args = ap.parse_args()
    sys.path.insert(0, args.msg_python)
    root = ET.parse(args.layout).getroot()

    # The checker must see a fault in each of these.
    faults = {"a renamed field": ("/pds/state/alpha_rad", "/pds/state/alpha_deg"),
              "a sub-message": ("/pds/state/vehicle_pos_ned_m/z", "/pds/state/vehicle_pos_ned_m"),
              "a field below a number": ("/flight/derived/V_r_mps", "/flight/derived/V_r_mps/x"),
              "an unknown topic": ("/flight/state/vehicle_euler_rad/y", "/flight/staet/vehicle_euler_rad/y")}
    failed = False
    text = ET.tostring(root).decode()
    for what, (good, bad) in faults.items():
        if good not in text:
            print("FAIL: the fault for %s needs the curve %s in the layout" % (what, good))
            failed = True
            continue
        broken = ET.fromstring(ET.tostring(root).replace(good.encode(), bad.encode()))
        if not any(bad in e for e in layout_errors(broken)):
            print("FAIL: the checker does not report %s (%s)" % (what, bad))
            failed = True

    errors = layout_errors(root)
    for e in errors:
        print("FAIL: %s: %s" % (args.layout, e))
    n = sum(1 for _ in root.iter("curve"))
    if errors or failed:
        return 1
    print("%s: %d curves, each a number field of its topic's message" % (args.layout, n))
    return 0


if __name__ == "__main__":
    sys.exit(main())
