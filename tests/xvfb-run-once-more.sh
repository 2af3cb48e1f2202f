#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Runs a command under xvfb-run; if it failed because the X server was not usable (Xvfb did
# not start, or the GLX connection was refused), tries again, up to three times in all (pvbatch
# met a bad X server connection on 3 of 10 tries here, and twice in a row once in a fresh
# clone's test run). Any other failure is reported as is.
#   xvfb-run-once-more.sh FIRST_DISPLAY COMMAND...
set -u
first="$1"; shift
log="$(mktemp)"
for attempt in 1 2 3; do
  # stderr goes to a file, not through a pipe: an X server left over from a failed start keeps
  # a pipe open and would make the reader wait for it forever.
  xvfb-run -n "$((first + 10 * (attempt - 1)))" -a -s "-screen 0 1280x1024x24" "$@" 2> "$log"
  status=$?
  cat "$log" >&2
  if [ "$status" -eq 0 ] || ! grep -q -E "bad X server connection|Xvfb failed to start|cannot open display" "$log"; then
    rm -f "$log"
    exit "$status"
  fi
  echo "the X server was not usable; trying once more" >&2
done
rm -f "$log"
exit "$status"
