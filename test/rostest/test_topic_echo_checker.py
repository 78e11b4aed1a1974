#!/usr/bin/python3
"""topic_echo_checker.one_number(): the number a `rostopic echo /topic/field` printed, also when
rostopic printed a warning before it (a loaded machine at stop 23: "WARNING: no messages received
and simulated time is active. Is /clock being published?" came first and failed plot_fields.test)."""
import os
import sys
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from topic_echo_checker import one_number  # noqa: E402


class OneNumber(unittest.TestCase):
    def test_the_field_value(self):
        self.assertEqual(one_number("1.5\n---\n"), 1.5)

    def test_after_rostopics_sim_time_warning(self):
        out = "WARNING: no messages received and simulated time is active.\nIs /clock being published?\n1.237\n---\n"
        self.assertEqual(one_number(out), 1.237)

    def test_not_a_number(self):
        self.assertIsNone(one_number("nan\n---\n"))
        self.assertIsNone(one_number("a: 1\nb: 2\n---\n"))
        self.assertIsNone(one_number("(no message within 120 s) \n"))
        self.assertIsNone(one_number("---\n"))


if __name__ == "__main__":
    unittest.main()
