#!/usr/bin/python3
"""ros_process_support.running(): a process that ends between the open and the read of its
/proc/PID/stat counts as gone (CI at stop 22: node_fault.py's watchdog case died of the
ProcessLookupError that read raised)."""
import builtins
import os
import signal
import subprocess
import sys
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ros_process_support  # noqa: E402


def child():
    return subprocess.Popen(["sleep", "60"])


class Running(unittest.TestCase):
    def test_a_live_process_runs(self):
        p = child()
        try:
            self.assertTrue(ros_process_support.running(p.pid))
        finally:
            p.kill()
            p.wait()

    def test_a_zombie_is_not_running(self):
        p = child()
        p.send_signal(signal.SIGKILL)
        os.waitid(os.P_PID, p.pid, os.WEXITED | os.WNOWAIT)  # dead, not reaped: a zombie
        try:
            self.assertFalse(ros_process_support.running(p.pid))
        finally:
            p.wait()

    def test_a_reaped_process_is_not_running(self):
        p = child()
        p.kill()
        p.wait()
        self.assertFalse(ros_process_support.running(p.pid))

    def test_a_process_reaped_between_open_and_read_is_not_running(self):
        p = child()
        real_open = builtins.open

        def open_then_reap(path, *args, **kwargs):
            f = real_open(path, *args, **kwargs)
            p.kill()
            p.wait()
            return f

        # The race the kernel allows, made certain: the read of an opened stat file of a reaped
        # process fails with ESRCH.
        with real_open("/proc/%d/stat" % p.pid) as f:
            p.kill()
            p.wait()
            with self.assertRaises(ProcessLookupError):
                f.read()
        p = child()
        ros_process_support.open = open_then_reap
        try:
            self.assertFalse(ros_process_support.running(p.pid))
        finally:
            del ros_process_support.open
            if p.poll() is None:
                p.kill()
                p.wait()


if __name__ == "__main__":
    unittest.main()
