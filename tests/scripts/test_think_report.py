"""scripts/think_report.py on hand-written think logs."""

import contextlib
import io
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import think_report  # noqa: E402


class ThinkReport(unittest.TestCase):
    def run_report(self, files):
        with tempfile.TemporaryDirectory() as d:
            for name, text in files.items():
                with open(os.path.join(d, name), "w") as f:
                    f.write(text)
            out = io.StringIO()
            with contextlib.redirect_stdout(out):
                rc = think_report.main(["think_report", d])
            return rc, out.getvalue()

    def test_summary_and_the_slowest_cycle_with_its_split(self):
        rc, out = self.run_report({
            "ss2d-2-think.csv": "cycle,think_ms,decide_ms\n1,1.0,0.5\n2,3.0,1.0\n",
            "ss2d-3-think.csv": "cycle,think_ms,decide_ms\n1,2.0,2.0\n2,10.0,9.0\n",
        })
        self.assertEqual(rc, 0)
        self.assertIn("think_cycles=4 think_mean_ms=4.0000", out)
        self.assertIn("think_max_ms=10.0000", out)
        self.assertRegex(out, r"slowest: .*ss2d-3-think.csv cycle 2: 10.000 ms "
                              r"\(deciding 9.000 ms, world 1.000 ms\)")

    def test_an_older_log_without_the_decision_column(self):
        rc, out = self.run_report({"ss2d-2-think.csv": "cycle,think_ms\n1,1.5\n"})
        self.assertEqual(rc, 0)
        self.assertRegex(out, r"slowest: .*cycle 1: 1.500 ms\n")

    def test_no_logs_is_an_error(self):
        rc, _ = self.run_report({})
        self.assertEqual(rc, 1)


if __name__ == "__main__":
    unittest.main()
