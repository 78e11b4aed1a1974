#!/usr/bin/python3
"""Broken configurations: each case runs a real node against the test's master with a bad scenario
and checks that it exits non-zero with one clear message naming the parameter and the bad key.

Cases come from the ~cases parameter: a list of {node, scenario, expect: [texts the message must
contain]}."""
import os
import subprocess
import unittest

import roslib.packages
import rospy
import rostest


class BrokenConfigs(unittest.TestCase):
    def test_each_broken_config_exits_with_a_clear_message(self):
        cases = rospy.get_param("~cases")
        timeout_s = float(rospy.get_param("~timeout_s"))
        self.assertGreater(len(cases), 0)
        for i, case in enumerate(cases):
            with self.subTest(case=i, node=case["node"], scenario=case["scenario"]):
                exe = roslib.packages.find_node("pds", case["node"])
                self.assertTrue(exe, "node %s not found" % case["node"])
                name = "broken_%d" % i
                # Private parameter remapping: the node reads /broken_i/scenario.
                run = subprocess.run([exe[0], "__name:=" + name, "_scenario:=" + case["scenario"]],
                                     stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                                     timeout=timeout_s, env=os.environ)
                self.assertNotEqual(run.returncode, 0, "the node accepted a broken scenario:\n" + run.stderr)
                self.assertLess(run.returncode, 128, "the node crashed (signal):\n" + run.stderr)
                errors = [l for l in run.stderr.splitlines() if ": error: " in l]
                self.assertEqual(len(errors), 1, "expected one error line, got:\n" + run.stderr)
                for text in ["parameter /%s/scenario" % name] + list(case["expect"]):
                    self.assertIn(text, errors[0])


if __name__ == "__main__":
    rospy.init_node("broken_config_checker")
    rostest.rosrun("pds", "broken_configs", BrokenConfigs)
