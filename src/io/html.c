#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "html.h"
#include "svg.h"

void bc_html_esc(FILE *f, const char *s)
{
	bc_svg_escape(f, s ? s : "");
}

void bc_html_pointer_token(char *buf, size_t len, const char *key)
{
	size_t o = 0;

	for (; key && *key && o + 3 < len; key++) {
		if (*key == '~' || *key == '/') {
			buf[o++] = '~';
			buf[o++] = *key == '~' ? '0' : '1';
		} else {
			buf[o++] = *key;
		}
	}
	buf[o] = '\0';
}

static const char page_css[] =
	"body { font-family: sans-serif; font-size: 14px; color: #222; margin: 2em auto; max-width: 1100px; "
	"padding: 0 1em; }\n"
	"header h1 { font-size: 1.6em; margin-bottom: 0.2em; }\n"
	"header p { margin: 0.2em 0; }\n"
	"#verdict { font-weight: bold; }\n"
	"#verdict[data-pass=\"true\"] { color: #1a7f37; }\n"
	"#verdict[data-pass=\"false\"] { color: #b3261e; }\n"
	"nav ul { list-style: none; padding: 0; display: flex; flex-wrap: wrap; gap: 0.4em 1.2em; }\n"
	"nav a { color: #0550ae; text-decoration: none; }\n"
	"section { margin-top: 2em; border-top: 2px solid #ccc; }\n"
	"h2 { font-size: 1.3em; }\n"
	"h3 { font-size: 1.05em; margin-bottom: 0.3em; }\n"
	".part { margin: 1em 0 1.5em 0; }\n"
	".part[data-pass=\"false\"] h3 { color: #b3261e; }\n"
	"code.command { display: block; font-size: 0.85em; background: #f4f4f4; padding: 0.3em 0.5em; "
	"white-space: pre-wrap; word-break: break-all; }\n"
	"p.na { color: #666; font-style: italic; }\n"
	"table.data { border-collapse: collapse; margin: 0.5em 0; font-size: 0.85em; }\n"
	"table.data caption { text-align: left; font-weight: bold; padding: 0.2em 0; }\n"
	"table.data th, table.data td { border: 1px solid #ccc; padding: 0.15em 0.45em; }\n"
	"table.data th { background: #f0f0f0; font-weight: normal; text-align: left; }\n"
	"table.data td { text-align: right; font-variant-numeric: tabular-nums; }\n"
	"table.data td[data-value=\"false\"] { color: #b3261e; }\n"
	"figure.diagram { margin: 1em 0; }\n"
	"figure.diagram svg { max-width: 100%; height: auto; }\n"
	"figcaption { font-size: 0.85em; color: #444; }\n"
	"pre.comment { font-size: 0.85em; background: #f8f8f8; padding: 0.5em; white-space: pre-wrap; }\n"
	"@page { size: A4; margin: 15mm; }\n"
	"@media print {\n"
	"  body { margin: 0; max-width: none; font-size: 10pt; }\n"
	"  nav { display: none; }\n"
	"  thead { display: table-header-group; }\n"
	"  tr, figure, .part > h3 { break-inside: avoid; page-break-inside: avoid; }\n"
	"  section { break-before: auto; }\n"
	"}\n";

void bc_html_style(FILE *f)
{
	const char *s = bc_svg_style(), *e;

	fputs(page_css, f);
	/* the diagrams' rules, one a line, each selector scoped to svg.diagram */
	for (; *s; s = e + (*e == '\n')) {
		const char *brace = strchr(s, '{'), *p, *q;

		e = strchr(s, '\n');
		if (!e)
			e = s + strlen(s);
		if (!brace || brace > e) {
			fprintf(f, "%.*s\n", (int)(e - s), s);
			continue;
		}
		for (p = s; p < brace; p = q + 1) {
			q = memchr(p, ',', (size_t)(brace - p));
			if (!q)
				q = brace;
			while (p < q && *p == ' ')
				p++;
			fprintf(f, "%ssvg.diagram %.*s", p == s ? "" : ", ", (int)(q - p), p);
			if (q == brace)
				break;
		}
		fprintf(f, "%.*s\n", (int)(e - brace), brace);
	}
}

/* Timings: JSON keeps them, the document leaves them out (same bytes for any -j). */
static int is_timing(const char *key)
{
	static const char *const t[] = { "monte_carlo.threads", "monte_carlo.seconds", "optimizer.wall_time" };
	size_t i, n = strlen(key);

	for (i = 0; i < sizeof t / sizeof t[0]; i++) {
		size_t m = strlen(t[i]);

		if (n >= m && strcmp(key + n - m, t[i]) == 0 && (n == m || key[n - m - 1] == '.'))
			return 1;
	}
	return 0;
}

#define HTML_CELL 1024

static void heading(FILE *f, const struct bc_ftable *t, size_t i, enum bc_units u)
{
	const char *us = bc_ftable_unit(t, i, u);

	bc_html_esc(f, bc_ftable_key(t, i));
	if (*us) {
		fputs(" [", f);
		bc_html_esc(f, us);
		fputc(']', f);
	}
}

/* A data cell: data-key (prefix + the flattened key), data-value as JSON
 * holds it, the table format's text. */
static void cell(FILE *f, const struct bc_ftable *t, size_t i, enum bc_units u, const char *prefix)
{
	char text[HTML_CELL], value[HTML_CELL];
	enum bc_fcell k = bc_ftable_cell(t, i, u, text, sizeof text, value, sizeof value);

	fputs("<td data-key=\"", f);
	bc_html_esc(f, prefix);
	bc_html_esc(f, bc_ftable_key(t, i));
	fputc('"', f);
	switch (k) {
	case BC_FC_NULL: fputs(" data-value=\"null\">-</td>", f); return;
	case BC_FC_NUM:
	case BC_FC_BOOL:
		fputs(" data-value=\"", f);
		bc_html_esc(f, value);
		fputc('"', f);
		break;
	default: break;
	}
	fputc('>', f);
	bc_html_esc(f, text);
	fputs("</td>", f);
}

static void caption(FILE *f, const char *c)
{
	fputs("<caption>", f);
	bc_html_esc(f, c);
	fputs("</caption>\n", f);
}

void bc_html_table(FILE *f, const struct bc_doc *d, const struct bc_onode *arr, const char *pointer,
		   const char *cap, enum bc_units u)
{
	struct bc_ftable *t = bc_ftable_open(d, arr, false);
	const struct bc_onode *row;
	size_t i;

	if (!t)
		return;
	fputs("<table class=\"data\" data-json=\"", f);
	bc_html_esc(f, pointer);
	fputs("\">\n", f);
	caption(f, cap);
	fputs("<thead><tr>", f);
	for (i = 0; i < bc_ftable_ncol(t); i++) {
		if (is_timing(bc_ftable_key(t, i)))
			continue;
		fputs("<th scope=\"col\" data-key=\"", f);
		bc_html_esc(f, bc_ftable_key(t, i));
		fputs("\">", f);
		heading(f, t, i, u);
		fputs("</th>", f);
	}
	fputs("</tr></thead>\n<tbody>\n", f);
	for (row = arr->child; row; row = row->next) {
		bc_ftable_fill(t, row, false);
		fputs("<tr>", f);
		for (i = 0; i < bc_ftable_ncol(t); i++)
			if (!is_timing(bc_ftable_key(t, i)))
				cell(f, t, i, u, "");
		fputs("</tr>\n", f);
	}
	fputs("</tbody>\n</table>\n", f);
	bc_ftable_close(t);
}

void bc_html_cell(FILE *f, const struct bc_doc *d, const struct bc_onode *row, const char *key, enum bc_units u)
{
	struct bc_ftable *t = row ? bc_ftable_open(d, row, true) : NULL;
	size_t i = 0;

	if (t) {
		bc_ftable_fill(t, row, true);
		for (i = 0; i < bc_ftable_ncol(t) && strcmp(bc_ftable_key(t, i), key) != 0; i++)
			;
	}
	if (t && i < bc_ftable_ncol(t)) {
		/* the record's key under the row's own pointer: result.KEY */
		cell(f, t, i, u, "result.");
	} else {
		fputs("<td data-key=\"result.", f);
		bc_html_esc(f, key);
		fputs("\" data-value=\"null\">-</td>", f);
	}
	bc_ftable_close(t);
}

static void tables_in(FILE *f, const struct bc_doc *d, const struct bc_onode *obj, const char *pointer, bool root,
		      const char *of, enum bc_units u)
{
	const struct bc_onode *c, *el;
	char ptr[1024], tok[256];
	int i;

	for (c = obj->child; c; c = c->next) {
		if (c->table_only || !c->key)
			continue;
		bc_html_pointer_token(tok, sizeof tok, c->key);
		snprintf(ptr, sizeof ptr, "%s/%s", pointer, tok);
		if (c->t == BC_O_OBJ) {
			tables_in(f, d, c, ptr, false, of, u);
		} else if (c->t == BC_O_ARR && c->child && bc_doc_is_table(d, c, root)) {
			char cap[256];

			/* a nested table names the element it belongs to */
			snprintf(cap, sizeof cap, "%s%s%s%s", c->label ? c->label : c->key, of ? " (" : "", of ? of : "",
				 of ? ")" : "");
			bc_html_table(f, d, c, ptr, cap, u);
			for (el = c->child, i = 0; el; el = el->next, i++) {
				const struct bc_onode *nm = el->t == BC_O_OBJ ? el->child : NULL;
				char ep[1100];

				while (nm && !(nm->key && strcmp(nm->key, "name") == 0))
					nm = nm->next;
				if (!nm || nm->t != BC_O_STR)
					nm = el->t == BC_O_OBJ && el->child && el->child->t == BC_O_STR ? el->child : NULL;
				snprintf(ep, sizeof ep, "%s/%d", ptr, i);
				tables_in(f, d, el, ep, false, nm && nm->str ? nm->str : of, u);
			}
		}
	}
}

void bc_html_result(FILE *f, const struct bc_doc *d, const struct bc_onode *result, const char *pointer,
		    const char *cap, enum bc_units u)
{
	struct bc_ftable *t = bc_ftable_open(d, result, true);
	size_t i, n = 0;

	if (t) {
		for (i = 0; i < bc_ftable_ncol(t); i++)
			n += !is_timing(bc_ftable_key(t, i));
	}
	if (t && n) {
		bc_ftable_fill(t, result, true);
		fputs("<table class=\"data scalars\" data-json=\"", f);
		bc_html_esc(f, pointer);
		fputs("\">\n", f);
		caption(f, cap);
		fputs("<tbody>\n", f);
		for (i = 0; i < bc_ftable_ncol(t); i++) {
			if (is_timing(bc_ftable_key(t, i)))
				continue;
			fputs("<tr><th scope=\"row\">", f);
			heading(f, t, i, u);
			fputs("</th>", f);
			cell(f, t, i, u, "");
			fputs("</tr>\n", f);
		}
		fputs("</tbody>\n</table>\n", f);
	}
	bc_ftable_close(t);
	tables_in(f, d, result, pointer, true, NULL, u);
}

/* Copy svg[0..n) with every id="X" as id="P-X" and #X references (url(#X),
 * href="#X") as #P-X. */
static void prefixed(FILE *f, const char *s, size_t n, const char *prefix)
{
	size_t i = 0;

	while (i < n) {
		if (n - i > 4 && strncmp(s + i, "id=\"", 4) == 0 && (i == 0 || s[i - 1] == ' ')) {
			fprintf(f, "id=\"%s-", prefix);
			i += 4;
		} else if (n - i > 5 && strncmp(s + i, "url(#", 5) == 0) {
			fprintf(f, "url(#%s-", prefix);
			i += 5;
		} else if (n - i > 7 && strncmp(s + i, "href=\"#", 7) == 0) {
			fprintf(f, "href=\"#%s-", prefix);
			i += 7;
		} else {
			fputc(s[i++], f);
		}
	}
}

static const char *find(const char *s, size_t n, const char *what)
{
	size_t m = strlen(what), i;

	for (i = 0; i + m <= n; i++)
		if (memcmp(s + i, what, m) == 0)
			return s + i;
	return NULL;
}

int bc_html_svg(FILE *f, const char *svg, size_t len, const char *prefix, const char *kind, const char *title,
		const char *desc)
{
	const char *root = find(svg, len, "<svg "), *rend, *body, *style_end, *end;
	const char *vb, *w, *h;
	size_t rl;

	if (!root)
		return -1;
	rend = memchr(root, '>', len - (size_t)(root - svg));
	end = find(svg, len, "</svg>");
	if (!rend || !end || end < rend)
		return -1;
	rl = (size_t)(rend - root);
	body = rend + 1;
	style_end = find(body, (size_t)(end - body), "</style>");
	if (style_end)
		body = style_end + strlen("</style>");
	if (*body == '\n')
		body++;
	vb = find(root, rl, "viewBox=\"");
	w = find(root, rl, "width=\"");
	h = find(root, rl, "height=\"");
	fputs("<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" class=\"diagram\" data-kind=\"", f);
	bc_html_esc(f, kind);
	fputs("\" role=\"img\" aria-label=\"", f);
	bc_html_esc(f, title);
	fputc('"', f);
	if (w)
		fprintf(f, " %.*s", (int)(strchr(w + 7, '"') - w + 1), w);
	if (h)
		fprintf(f, " %.*s", (int)(strchr(h + 8, '"') - h + 1), h);
	if (vb)
		fprintf(f, " %.*s", (int)(strchr(vb + 9, '"') - vb + 1), vb);
	fputs(">\n<title>", f);
	bc_html_esc(f, title);
	fputs("</title>\n<desc>", f);
	bc_html_esc(f, desc);
	fputs("</desc>\n", f);
	prefixed(f, body, (size_t)(end - body), prefix);
	fputs("</svg>\n", f);
	return 0;
}
