# SPDX-License-Identifier: BSD-3-Clause
"""Runs a command that must fail: checks its exit code and that its stderr holds a message.

    check_error.py CODE MESSAGE COMMAND...
"""
import subprocess
import sys


def main(code, message, command):
    result = subprocess.run(command, capture_output=True, text=True, timeout=120)
    if result.returncode != code:
        print(f"FAIL: exit code {result.returncode}, expected {code}\n{result.stderr}")
        return 1
    if message not in result.stderr:
        print(f"FAIL: stderr does not say {message!r}:\n{result.stderr}")
        return 1
    print(f"exit code {code}: {message}")
    return 0


if __name__ == "__main__":
    sys.exit(main(int(sys.argv[1]), sys.argv[2], sys.argv[3:]))
