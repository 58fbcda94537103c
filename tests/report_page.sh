#!/usr/bin/env bash
# The report as a reader meets it: `eulerlab report --quick` rendered in headless Chromium,
# every image loaded (natural width > 0) and inside a figure with a caption, no link dead, and a screenshot of the page
# (REPORT_DIR/index-screenshot.png) to look at. Skipped (exit 77) without Chromium
# (Debian package chromium).
# Usage: report_page.sh EULERLAB REPORT_DIR
set -u
exe=$1
report=$2
chromium=$(command -v chromium || true)
if [ -z "$chromium" ]; then
    echo "SKIPPED: chromium is not installed (apt-get install chromium)"
    exit 77
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$(dirname "$0")/cli_checks.sh"

expect 0 "report --quick" -- "$exe" report --quick --out "$report"
flags=(--headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking
       --disable-component-update --disable-sync --user-data-dir="$work/profile" --allow-file-access-from-files)
page="file://$(cd "$report" && pwd)/index.html"
checker="file://$(cd "$(dirname "$0")" && pwd)/report_page_check.html"
timeout 120 "$chromium" "${flags[@]}" --virtual-time-budget=20000 --dump-dom "$checker?$page" \
    >"$work/dom.html" 2>"$work/chromium.err"
verdict=$(grep -o "VERDICT[^<]*" "$work/dom.html" | head -1)
echo "$verdict"
grep -E "^(broken image|uncaptioned image|dead link): " "$work/dom.html" | sed 's/^/  /'
case "$verdict" in
    "VERDICT images "*" broken 0 links "*" dead 0 uncaptioned 0") ok ;;
    *) fail "page check: ${verdict:-no verdict}"; tail -5 "$work/chromium.err" ;;
esac
# At least the chapter's frames, the comparisons and one plot per study.
n=$(echo "$verdict" | awk '{print $3}')
[ "${n:-0}" -ge 9 ] && ok || fail "only ${n:-0} images on the page"
timeout 120 "$chromium" "${flags[@]}" --window-size=1200,3000 --screenshot="$report/index-screenshot.png" "$page" \
    >/dev/null 2>&1 && [ -s "$report/index-screenshot.png" ] && ok || fail "screenshot"
cli_summary report_page
