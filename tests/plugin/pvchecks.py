# SPDX-License-Identifier: BSD-3-Clause
"""What the pvpython tests share: checks that record a failure and go on (so one run reports
every fault), and fetching an output port's data as it is."""
import sys

from paraview import servermanager

FAILURES = []


def check(condition, message):
    """Record a failed expectation and go on, so one run reports every fault."""
    if not condition:
        FAILURES.append(message)
        print("FAIL: " + message, file=sys.stderr)
    return condition


def fetch(proxy, port):
    """Bring one output port's data to the client as it is (arg1=0 makes the reduction a
    pass-through, so field data survive; the default append helpers would drop them)."""
    return servermanager.Fetch(proxy, 0, None, port)
