#!/usr/bin/env bash
# Opens a report.html in headless Chromium and checks that every <img> decoded (naturalWidth > 0)
# and that nothing refers outside the file (report.html is meant to be self-contained).
#   pipelines/check_report_html.sh runs/demo/report/report.html
# Prints "images N broken B external E" and the offending sources; exit 0 if B = E = 0, 1 if
# not, 2 if Chromium is missing or produced no verdict.
set -euo pipefail
[ $# -eq 1 ] || { echo "usage: $0 REPORT.html" >&2; exit 2; }
report="$1"
[ -f "$report" ] || { echo "$report: no such file" >&2; exit 2; }
browser="$(command -v chromium || command -v chromium-browser || true)"
[ -n "$browser" ] || { echo "chromium not found (Debian package chromium; ./jetgroove installs it)" >&2; exit 2; }

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
# The probe runs after the load event, when every image has either decoded or failed. It
# writes its verdict into the DOM, which --dump-dom prints. A copy of the file in a scratch
# directory is checked, so a reference relative to the report's folder cannot resolve.
probe='<script>window.addEventListener("load", () => {
  const imgs = [...document.images];
  const broken = imgs.filter(i => !(i.complete && i.naturalWidth > 0)).map(i => i.src.slice(0, 60));
  const external = [...document.querySelectorAll("[src],[href]")]
    .map(e => e.getAttribute("src") ?? e.getAttribute("href"))
    .filter(u => !u.startsWith("data:") && !u.startsWith("#"));
  const out = document.createElement("pre");
  out.id = "jetgroove-probe";
  out.textContent = "JETGROOVE-PROBE images " + imgs.length + " broken " + broken.length +
    " external " + external.length + (broken.length ? " broken: " + broken.join(" ") : "") +
    (external.length ? " external: " + external.join(" ") : "") + " END";
  document.body.appendChild(out);
});</script>'
python3 - "$report" "$work/report.html" "$probe" <<'EOF'
import sys
text = open(sys.argv[1], encoding="utf-8").read()
at = text.rfind("</body>")
at = len(text) if at < 0 else at
open(sys.argv[2], "w", encoding="utf-8").write(text[:at] + sys.argv[3] + text[at:])
EOF
dom="$(timeout 120 "$browser" --headless --disable-gpu --no-sandbox --no-first-run \
        --user-data-dir="$work/profile" --virtual-time-budget=10000 --dump-dom \
        "file://$work/report.html" 2>"$work/chromium.log" || true)"
verdict="$(grep -o 'JETGROOVE-PROBE.*END' <<<"$dom" || true)"
if [ -z "$verdict" ]; then
  echo "$report: chromium gave no verdict; its log:" >&2
  tail -20 "$work/chromium.log" >&2
  exit 2
fi
verdict="${verdict#JETGROOVE-PROBE }"
echo "$report: ${verdict% END}"
grep -q 'broken 0 external 0' <<<"$verdict"
