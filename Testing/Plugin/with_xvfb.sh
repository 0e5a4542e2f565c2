#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Runs a command under a virtual X server of its own (the ParaView GUI and pvpython's
# rendering need X). Xvfb picks a free display and writes its number only once it accepts
# connections (-displayfd), so the command never races the server's start.
#   with_xvfb.sh COMMAND [ARGUMENTS...]
set -eu
fifo=$(mktemp -u)
mkfifo "$fifo"
Xvfb -displayfd 3 -screen 0 1600x1000x24 -nolisten tcp 3>"$fifo" 2>/dev/null &
server=$!
trap 'kill "$server" 2>/dev/null; rm -f "$fifo"' EXIT
read -r display <"$fifo"
export DISPLAY=":$display"
# and a client gets through (under load the first connections were refused)
tries=0
until xdpyinfo >/dev/null 2>&1; do
  tries=$((tries + 1))
  [ "$tries" -lt 40 ] || { echo "with_xvfb.sh: the X server on $DISPLAY accepts no client" >&2; exit 1; }
  sleep 0.25
done
"$@"
