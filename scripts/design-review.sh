#!/bin/sh
# design-review.sh: for every vehicle in a folder, fit the proportioning valve
# (brakecalc proportion --optimize) and check compliance (brakecalc check),
# and write a CSV summary.
#
#   scripts/design-review.sh [-b BRAKECALC] [-o OUT.csv] [-s STD[,STD...]] [-r DIR] FOLDER [-- PROPORTION-OPTIONS...]
#
# -r DIR also writes DIR/NAME.html, brakecalc's design-review report of each
# NAME.yaml (with -s: those standards), and DIR/index.html: a table
# (id="vehicles") with a row per vehicle (data-file, data-pass: its report's
# verdict), a link to its report and its standards' verdicts.
# One row per vehicle: file, knee [Pa], slope, min_margin, binding, pass,
# front_first, evaluations, compliance. pass is true/false, or "n/a: reason"
# when the vehicle has no requirements and the FMVSS 105 triangles do not
# apply to it. compliance lists "standard:pass|fail|n/a" for the standards of
# -s, else those of the file's review: key ("none" when neither names any;
# -s none checks no standard).
# Exit 0 when everything that applies passes, 1 when something fails, 2 when
# brakecalc reports an error for a file (its row says "error").
set -u
bc=brakecalc
out=-
stds=
rdir=
usage() { echo "usage: $0 [-b brakecalc] [-o out.csv] [-s std,...] [-r DIR] FOLDER [-- options]" >&2; exit 2; }
while getopts b:o:s:r: opt; do
	case $opt in
	b) bc=$OPTARG ;;
	o) out=$OPTARG ;;
	s) stds=$OPTARG ;;
	r) rdir=${OPTARG%/} ;;
	*) usage ;;
	esac
done
shift $((OPTIND - 1))
[ $# -ge 1 ] || usage
dir=${1%/}
shift
[ "${1:-}" = "--" ] && shift
[ -d "$dir" ] || { echo "design-review: $dir: not a folder" >&2; exit 2; }
if [ -n "$rdir" ]; then
	mkdir -p "$rdir" || exit 2
fi
tmp=$(mktemp "${TMPDIR:-/tmp}/review.XXXXXX") || exit 2
trap 'rm -f "$tmp" "$tmp.csv" "$tmp.err" "$tmp.idx"' EXIT
: >"$tmp.idx"
# esc TEXT: TEXT for HTML (& < > ")
esc() { printf '%s' "$1" | sed 's/&/\&amp;/g; s/</\&lt;/g; s/>/\&gt;/g; s/"/\&quot;/g'; }
status=0
worse() { [ "$1" -gt "$status" ] && status=$1; }

# jtop KEY FILE: a top-level scalar of brakecalc's JSON (one key per line,
# top-level keys indented by two spaces), without quotes.
jtop() { sed -n "s/^  \"$1\": \(.*\)$/\1/p" "$2" | head -1 | sed 's/,$//; s/^"//; s/"$//'; }

{
	printf 'file,knee [Pa],slope,min_margin,binding,pass,front_first,evaluations,compliance\r\n'
	for f in "$dir"/*.yaml; do
		[ -e "$f" ] || continue
		if ! "$bc" show "$f" -f json >"$tmp" 2>"$tmp.err"; then
			printf '"%s",,,,,error,,,error\r\n' "$f"
			status=2
			continue
		fi
		list=$stds
		[ -n "$list" ] || list=$(jtop review_standards "$tmp")
		[ "$list" = none ] && list=
		# the design-review report (-r)
		if [ -n "$rdir" ]; then
			name=$(basename "$f" .yaml)
			if [ -n "$list" ]; then
				"$bc" report "$f" --standard "$list" -o "$rdir/$name.html" 2>"$tmp.err"
			else
				"$bc" report "$f" -o "$rdir/$name.html" 2>"$tmp.err"
			fi
			rc=$?
			if [ $rc -ge 2 ]; then
				verdict=error
				status=2
			else
				[ $rc -eq 1 ] && worse 1
				verdict=$(sed -n 's/.*<p id="verdict" data-pass="\([^"]*\)".*/\1/p' "$rdir/$name.html" | head -1)
			fi
			printf '%s\t%s\t%s\n' "$f" "$name" "$verdict" >>"$tmp.idx"
		fi
		# compliance
		comp=
		for s in $(printf '%s' "$list" | tr ',' ' '); do
			"$bc" check "$f" --standard "$s" -f json >"$tmp" 2>"$tmp.err"
			rc=$?
			if [ $rc -ge 2 ]; then
				v=error
				status=2
			elif [ "$(jtop applicable "$tmp")" = false ]; then
				v=n/a
			elif [ $rc -eq 1 ]; then
				v=fail
				worse 1
			else
				v=pass
			fi
			comp="$comp${comp:+; }$s:$v"
		done
		[ -n "$comp" ] || comp=none
		# proportioning valve
		"$bc" proportion "$f" --optimize -f json "$@" >"$tmp" 2>"$tmp.err"
		rc=$?
		if [ $rc -ge 2 ]; then
			"$bc" check "$f" --standard fmvss105-gillespie -f json >"$tmp" 2>/dev/null
			if [ "$(jtop applicable "$tmp")" = false ]; then
				printf '"%s",,,,,"n/a: %s",,,"%s"\r\n' "$f" "$(jtop reason "$tmp")" "$comp"
			else
				printf '"%s",,,,,error,,,"%s"\r\n' "$f" "$comp"
				status=2
			fi
			continue
		fi
		[ $rc -eq 1 ] && worse 1
		awk -v file="$f" -v comp="$comp" '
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
				printf "\"%s\",%s,%s,%s,%s,%s,%s,%s,\"%s\"\r\n", file, knee, slope, mm, b, pass, ff, ev, comp
			}' "$tmp"
	done
} >"$tmp.csv"
if [ "$out" = "-" ]; then cat "$tmp.csv"; else cp "$tmp.csv" "$out"; fi
if [ -n "$rdir" ]; then
	{
		printf '<!DOCTYPE html>\n<html lang="en" xmlns="http://www.w3.org/1999/xhtml">\n<head>\n<meta charset="utf-8"/>\n'
		printf '<title>Design review: %s</title>\n' "$(esc "$dir")"
		printf '<style>\nbody { font-family: sans-serif; margin: 2em; }\ntable { border-collapse: collapse; }\n'
		printf 'th, td { border: 1px solid #ccc; padding: 0.2em 0.6em; text-align: left; }\n</style>\n</head>\n<body>\n'
		printf '<h1>Design review: %s</h1>\n<table id="vehicles">\n' "$(esc "$dir")"
		printf '<thead><tr><th scope="col">vehicle</th><th scope="col">verdict</th><th scope="col">standards</th></tr></thead>\n<tbody>\n'
		while IFS='	' read -r f name verdict; do
			comp=$(awk -F, -v f="\"$f\"" '$1 == f { print $NF }' "$tmp.csv" | tr -d '\r"')
			printf '<tr data-file="%s" data-pass="%s"><td><a href="%s.html">%s</a></td><td>%s</td><td>%s</td></tr>\n' \
				"$(esc "$f")" "$(esc "$verdict")" "$(esc "$name")" "$(esc "$name")" "$(esc "$verdict")" "$(esc "$comp")"
		done <"$tmp.idx"
		printf '</tbody>\n</table>\n</body>\n</html>\n'
	} >"$rdir/index.html"
fi
exit $status
