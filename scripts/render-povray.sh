#!/usr/bin/env bash
# Renders the POV-Ray scenes `motive run SCENARIO --povray DIR` wrote (one
# DIR/frame_NNNNN.pov per output row) into DIR/frame_NNNNN.png with Debian's
# povray, then joins them into DIR/replay.mp4 with ffmpeg when it is present.
#   scripts/render-povray.sh DIR [WIDTH HEIGHT [FPS]]   (default 960 540, 50)
# FPS is the frames' rate: the run's output rate for real time.  Frames
# already rendered are kept (delete the PNGs to render again).
set -euo pipefail
dir=${1:?usage: render-povray.sh DIR [WIDTH HEIGHT [FPS]]}
width=${2:-960} height=${3:-540} fps=${4:-50}
[ -d "$dir" ] || { echo "render-povray.sh: '$dir' is not a directory" >&2; exit 2; }
command -v povray >/dev/null || { echo "render-povray.sh: povray is not installed (apt-get install povray)" >&2; exit 2; }
shopt -s nullglob
frames=("$dir"/frame_*.pov)
((${#frames[@]})) || { echo "render-povray.sh: no frame_*.pov in '$dir'" >&2; exit 2; }
n=0
for f in "${frames[@]}"; do
  png=${f%.pov}.png
  if [ ! -s "$png" ]; then
    (cd "$dir" && povray "+I$(basename "$f")" "+O$(basename "$png")" "+W$width" "+H$height" -D +A0.3 +Q9 \
       -GA -GD -GR -GS >/dev/null 2>&1) || { echo "render-povray.sh: povray failed on $f" >&2; exit 1; }
  fi
  n=$((n + 1))
  printf '\r%d / %d frames' "$n" "${#frames[@]}" >&2
done
echo >&2
if command -v ffmpeg >/dev/null; then
  ffmpeg -loglevel error -y -framerate "$fps" -i "$dir/frame_%05d.png" -c:v libx264 -pix_fmt yuv420p \
    -vf "pad=ceil(iw/2)*2:ceil(ih/2)*2" "$dir/replay.mp4"
  echo "video: $dir/replay.mp4"
else
  echo "ffmpeg is not installed: the frames are $dir/frame_*.png"
fi
