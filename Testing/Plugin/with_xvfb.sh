#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Runs a command under a virtual X server of its own (the ParaView GUI and pvpython's
# rendering need X). Xvfb picks a free display and writes its number only once it accepts
# connections (-displayfd), so the command never races the server's start; -noreset keeps
# it from resetting when its last client leaves (pvpython opens the display more than once,
# and a connection during a reset is refused: "bad X server connection").
#   with_xvfb.sh COMMAND [ARGUMENTS...]
set -eu
work=$(mktemp -d)
mkfifo "$work/fifo"
Xvfb -displayfd 3 -screen 0 1600x1000x24 -nolisten tcp -noreset 3>"$work/fifo" 2>"$work/xvfb.log" &
server=$!
trap 'kill "$server" 2>/dev/null; rm -rf "$work"' EXIT
read -r display <"$work/fifo"
export DISPLAY=":$display"
status=0
"$@" || status=$?
if [ "$status" -ne 0 ] && ! kill -0 "$server" 2>/dev/null; then
  echo "with_xvfb.sh: the X server on $DISPLAY died under the command; its log:" >&2
  cat "$work/xvfb.log" >&2
fi
exit "$status"
