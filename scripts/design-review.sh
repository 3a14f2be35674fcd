#!/bin/sh
# design-review.sh: fit the proportioning valve of every vehicle in a folder
# (brakecalc proportion --optimize) and write a CSV summary.
#
#   scripts/design-review.sh [-b BRAKECALC] [-o OUT.csv] FOLDER [-- PROPORTION-OPTIONS...]
#
# One row per vehicle: file, knee [Pa], slope, min_margin, binding, pass,
# front_first, evaluations. Exit 0 when every vehicle passes, 1 when any cannot
# pass, 2 when brakecalc reports an error for a file (its row says "error").
set -u
bc=brakecalc
out=-
while getopts b:o: opt; do
	case $opt in
	b) bc=$OPTARG ;;
	o) out=$OPTARG ;;
	*) echo "usage: $0 [-b brakecalc] [-o out.csv] FOLDER [-- options]" >&2; exit 2 ;;
	esac
done
shift $((OPTIND - 1))
[ $# -ge 1 ] || { echo "usage: $0 [-b brakecalc] [-o out.csv] FOLDER [-- options]" >&2; exit 2; }
dir=$1
shift
[ "${1:-}" = "--" ] && shift
[ -d "$dir" ] || { echo "design-review: $dir: not a folder" >&2; exit 2; }
tmp=$(mktemp "${TMPDIR:-/tmp}/review.XXXXXX") || exit 2
trap 'rm -f "$tmp"' EXIT
status=0
{
	printf 'file,knee [Pa],slope,min_margin,binding,pass,front_first,evaluations\r\n'
	for f in "$dir"/*.yaml; do
		[ -e "$f" ] || continue
		"$bc" proportion "$f" --optimize -f json "$@" >"$tmp" 2>/dev/null
		rc=$?
		if [ $rc -ge 2 ]; then
			printf '"%s",,,,,error,,\r\n' "$f"
			status=2
			continue
		fi
		[ $rc -eq 1 ] && [ $status -eq 0 ] && status=1
		# brakecalc's JSON puts one key per line: top-level keys at two
		# spaces, the valve's at four.
		awk -v file="$f" '
			/^  "valve": \{/ { invalve = 1; next }
			invalve && /^  \}/ { invalve = 0 }
			invalve && /^    "knee": / { knee = $2 }
			invalve && /^    "slope": / { slope = $2 }
			/^  "min_margin": / { mm = $2 }
			/^  "binding": / { b = $2 }
			/^  "pass": / { pass = $2 }
			/^  "front_first": / { ff = $2 }
			/^    "evaluations": / { ev = $2 }
			END {
				gsub(/[",]/, "", knee); gsub(/[",]/, "", slope); gsub(/[",]/, "", mm)
				gsub(/[",]/, "", b); gsub(/[",]/, "", pass); gsub(/[",]/, "", ff); gsub(/[",]/, "", ev)
				printf "\"%s\",%s,%s,%s,%s,%s,%s,%s\r\n", file, knee, slope, mm, b, pass, ff, ev
			}' "$tmp"
	done
} >"$tmp.csv"
if [ "$out" = "-" ]; then cat "$tmp.csv"; else cp "$tmp.csv" "$out"; fi
rm -f "$tmp.csv"
exit $status
