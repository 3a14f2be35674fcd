#!/bin/sh
# Install brakecalc's build and test dependencies from Debian's packages.
# As root and with something missing: runs apt-get. Otherwise prints the line to run.
# build: libyaml-dev libnlopt-dev check pkg-config; tests only: mandoc valgrind
# clang libclang-rt-14-dev (libFuzzer), libxml2-utils (xmllint), librsvg2-bin
# (rsvg-convert, renders the diagrams), tidy (HTML Tidy, checks the report),
# chromium (renders the report: scripts/render-report.sh)
pkgs="libyaml-dev libnlopt-dev check pkg-config mandoc valgrind clang libclang-rt-14-dev libxml2-utils librsvg2-bin tidy chromium"
missing=""
for p in $pkgs; do
	dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
if [ -z "$missing" ]; then
	echo "deps: all installed ($pkgs)"
	exit 0
fi
if [ "$(id -u)" -eq 0 ] && command -v apt-get >/dev/null 2>&1; then
	apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $missing
else
	echo "deps: missing:$missing"
	echo "run: sudo apt-get install -y$missing"
	exit 1
fi
