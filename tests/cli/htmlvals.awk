# htmlvals: every data cell of a brakecalc report's tables as "PATH VALUE",
# PATH the JSON path (dotted, for jget) of the cell: its table's data-json
# pointer, the row index (array tables) or the row's own data-json (a part
# row), then the cell's data-key. Per-axle column groups (axles.NAME.KEY) are
# left out: their JSON path goes through the element named NAME.
function path(p) { sub(/^\//, "", p); gsub(/\//, ".", p); return p }
/<table class="data/ {
	match($0, /data-json="[^"]*"/); ptr = substr($0, RSTART + 11, RLENGTH - 12)
	scal = ($0 ~ /class="data scalars"/); row = -1; next
}
/<\/table>/ { ptr = ""; next }
ptr != "" && /<tr/ {
	base = ""
	if (match($0, /<tr class="part"[^>]*data-json="[^"]*"/)) {
		s = substr($0, RSTART, RLENGTH); match(s, /data-json="[^"]*"/); base = substr(s, RSTART + 11, RLENGTH - 12)
	} else if (!scal && $0 ~ /<td/) {
		row++; base = ptr "/" row
	} else base = ptr
	s = $0
	while (match(s, /<td data-key="[^"]*" data-value="[^"]*"/)) {
		c = substr(s, RSTART, RLENGTH); s = substr(s, RSTART + RLENGTH)
		match(c, /data-key="[^"]*"/); k = substr(c, RSTART + 10, RLENGTH - 11)
		match(c, /data-value="[^"]*"/); v = substr(c, RSTART + 12, RLENGTH - 13)
		if (k ~ /^(result\.)?(axles|couplings|units)\./) continue
		print path(base) "." k, v
	}
}
