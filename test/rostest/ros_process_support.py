"""Helpers of the Python scripts that run ROS processes (node_fault.py, test/rviz/test_rviz_config.py)."""
import socket


def free_port():
    """A TCP port on localhost nobody listens on now: for a master of the test's own."""
    s = socket.socket()
    s.bind(("localhost", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def running(pid):
    """Alive and not a zombie. A process can end between the open and the read of its stat file:
    the read then fails with ESRCH (ProcessLookupError), which means gone, as a missing file does."""
    try:
        with open("/proc/%d/stat" % pid) as f:
            return f.read().rsplit(")", 1)[1].split()[0] != "Z"
    except (FileNotFoundError, ProcessLookupError):
        return False
