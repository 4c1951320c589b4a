#!/usr/bin/env bash
# The README's ParaView screenshot: the GUI under Xvfb, captured with xwd (x11-apps) and
# converted by ImageMagick (docs/environment.md), the Properties panel scrolled to the view's
# Light Scattering group with xdotool. Not part of the tests; needs
#   apt-get install x11-apps imagemagick xdotool
# Usage: eval "$(./pss env paraview5.11)"; docs/tools/gui_screenshot.sh OUT.png
set -euo pipefail
out=${1:?usage: gui_screenshot.sh OUT.png}
here=$(cd "$(dirname "$0")" && pwd)
display=:$((200 + $$ % 500))
Xvfb "$display" -screen 0 1600x1000x24 -noreset &
xvfb=$!
trap 'kill $xvfb' EXIT
sleep 2
DISPLAY=$display paraview -geometry 1600x1000+0+0 --dr --script="$here/gui_screenshot.py" &
pv=$!
sleep "${PSS_GUI_WAIT:-45}"
# The Properties panel taller (the Pipeline Browser's dock closed: its x at the top right),
# then the wheel over it: past ParaView's own view properties to ours, at the end.
DISPLAY=$display xdotool mousemove 285 151 click 1
sleep 2
DISPLAY=$display xdotool mousemove 130 900 click --repeat "${PSS_GUI_SCROLL:-40}" --delay 50 5
sleep 3
DISPLAY=$display xwd -root -silent > "$out.xwd"
kill $pv || true
/usr/bin/convert "$out.xwd" "$out"
rm -f "$out.xwd"
echo "$out"
