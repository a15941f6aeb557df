#!/bin/sh
# Pictures in docs/user-guide.md: the viewer's first view, its UI at scale 2 and a 3-manifold
# cut open and sliced (the built viewer under a virtual X display); curves as lines and tubes
# and s3 cut and sliced by `spacewalk render` (headless).
#   scripts/user-guide-images.sh [BUILD_DIR]   (default: build)
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
bin="${1:-$root/build}/spacewalk"
out="$root/docs/images"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
[ -x "$bin" ] || { echo "user-guide-images: $bin: not built" >&2; exit 1; }

# view NAME SPEC FLAGS SCRIPT-LINES: one screenshot of the viewer at 1280x800.
view() {
  name=$1 spec=$2 flags=$3
  printf '%s\nscreenshot %s\n' "$4" "$out/$name.png" >"$tmp/$name.txt"
  # shellcheck disable=SC2086
  xvfb-run -a -s '-screen 0 1600x1000x24' "$bin" view "$spec" --script "$tmp/$name.txt" \
    --exit-after 1 --width 1280 --height 800 -f $flags 2>"$tmp/$name.log" ||
    { cat "$tmp/$name.log" >&2; exit 1; }
  echo "wrote $out/$name.png"
}

view viewer-first-view spun-trefoil "" "anim 0
frames 2"
view viewer-ui-scale2 torus "--ui-scale 2" "anim 0
sections on"
view viewer-s3-whole s3 "" "anim 0
walk 30 0.3 6
cut off"
view viewer-s3-cut s3 "" "anim 0
walk 30 0.3 6
cut ball 0.45"
view viewer-s3-slice s3 "" "anim 0
walk 30 0.3 6
slice on"

# render NAME ARGS...: one headless picture (EGL).
render() {
  name=$1
  shift
  "$bin" render "$@" --size 640x480 -q -f -o "$out/$name.png" 2>"$tmp/$name.log" ||
    { cat "$tmp/$name.log" >&2; exit 1; }
  echo "wrote $out/$name.png"
}

render render-knot-lines torus-knot
render render-knot-tubes torus-knot --tubes
render render-s3-cut s3 --cut 0.6
render render-s3-slice s3 --slice
