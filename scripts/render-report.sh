#!/bin/sh
# render-report.sh: check brakecalc HTML design-review reports in a real
# browser (headless Chromium, Debian package chromium).
#
#   scripts/render-report.sh FILE.html...
#
# Each file must: take a screenshot (1000x1400) that differs from an empty
# page's, or the report is blank; dump a DOM that holds an <h1> and every
# <section id="ID"> of the file with its <h2> (the file needs at least one
# section); print to a PDF (starting %PDF) whose pages are A4 through the
# report's own @page { size: A4 }: MediaBox 595.28 x 841.89 pt, give or take
# 1.5. Exit 0 when every file passes, 1 when one fails, 2 when chromium is not
# installed or no FILE is given.
set -u
[ $# -ge 1 ] || { echo "usage: $0 FILE.html..." >&2; exit 2; }
command -v chromium >/dev/null 2>&1 || {
	echo "render-report: chromium is not installed (Debian package chromium)" >&2
	exit 2
}
t=$(mktemp -d "${TMPDIR:-/tmp}/report.XXXXXX") || exit 2
trap 'rm -rf "$t"' EXIT
trap 'exit 2' HUP INT TERM
mkdir "$t/home" && HOME=$t/home && export HOME
# chrome ARGS...: one headless run (CI runs as root, hence --no-sandbox) with
# a throw-away profile, after 2 s of virtual time so that timers in the page
# have run; its noise on stderr is discarded.
chrome() {
	timeout 60 chromium --headless --no-sandbox --disable-gpu --no-first-run \
		--virtual-time-budget=2000 --user-data-dir="$t/profile" "$@" 2>/dev/null
}
shot() { chrome --hide-scrollbars --window-size=1000,1400 --screenshot="$2" "$1" >/dev/null && [ -s "$2" ]; }
url() { printf 'file://%s/%s\n' "$(cd "$(dirname "$1")" && pwd)" "$(basename "$1")"; }
echo '<!DOCTYPE html><html lang="en"><head><meta charset="utf-8"/><title>x</title></head><body></body></html>' >"$t/empty.html"
shot "$(url "$t/empty.html")" "$t/empty.png" || {
	echo "render-report: chromium could not render an empty page" >&2
	exit 2
}
pass=0
fail=0
n=0
bad() { echo "render-report: $f: $*"; ok=no; }
for f in "$@"; do
	n=$((n + 1))
	o=$t/$n
	ok=yes
	if [ ! -f "$f" ]; then
		bad "no such file"
		fail=$((fail + 1))
		continue
	fi
	u=$(url "$f")
	# 1. not blank
	if ! shot "$u" "$o.png"; then
		bad "chromium could not take a screenshot"
	elif cmp -s "$o.png" "$t/empty.png"; then
		bad "the report is blank (its screenshot is that of an empty page)"
	fi
	# 2. the DOM holds the <h1> and every section with its <h2>: one line per
	# <section, cut at its </section>
	if chrome --dump-dom "$u" >"$o.dom" && [ -s "$o.dom" ]; then
		grep -q '<h1' "$o.dom" || bad "the DOM has no <h1>"
		ids=$(sed -n 's/.*<section id="\([^"]*\)".*/\1/p' "$f")
		[ -n "$ids" ] || bad 'the file has no <section id="...">'
		tr '\n' ' ' <"$o.dom" | sed 's/<section[ >]/\
&/g' | sed 's|</section>.*||' >"$o.sec"
		for id in $ids; do
			grep -F "<section id=\"$id\"" "$o.sec" | grep -q '<h2' ||
				bad "section $id is not in the DOM with its <h2>"
		done
	else
		bad "chromium could not dump the DOM"
	fi
	# 3. an A4 PDF, from the report's CSS alone (chromium ignores switches it
	# does not know, so older ones just ignore --no-pdf-header-footer)
	chrome --no-pdf-header-footer --print-to-pdf="$o.pdf" "$u" >/dev/null
	if [ ! -s "$o.pdf" ] || [ "$(head -c 4 "$o.pdf")" != %PDF ]; then
		bad "chromium printed no PDF"
	elif ! size=$(grep -a -o '/MediaBox *\[[^]]*\]' "$o.pdf" | tr '[]' '  ' |
		awk '{ n++; w = $4 - $2; h = $5 - $3
			if (w < 594 || w > 597 || h < 840 || h > 843) { print w " x " h " pt"; exit 1 } }
			END { if (!n) { print "none"; exit 1 } }'); then
		if [ "$size" = none ]; then
			bad "the PDF has no readable /MediaBox"
		else
			bad "a PDF page is $size, not A4 (595.28 x 841.89 pt)"
		fi
	fi
	if [ $ok = yes ]; then pass=$((pass + 1)); else fail=$((fail + 1)); fi
done
echo "render-report (chromium): $pass passed, $fail failed"
[ $fail -eq 0 ]
