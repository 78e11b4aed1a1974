"""Helpers of the Python scripts that run ROS processes (node_fault.py, test/rviz/test_rviz_config.py)."""
import socket


def free_port():
    """A TCP port on localhost nobody listens on now: for a master of the test's own."""
    s = socket.socket()
    s.bind(("localhost", 0))
    port = s.getsockname()[1]
    s.close()
    return port
