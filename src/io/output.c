#include <float.h>
#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <stdint.h>
#include <string.h>

#include "bc_core.h"
#include "output.h"

#define IN_M 0.0254
#define FT_M 0.3048
#define LBF_N (0.45359237 * BC_G0)
#define PSI_PA (LBF_N / (IN_M * IN_M))

static const struct {
	const char *si;
	double si_f;
	const char *us;
	double us_f;
} qty_units[BC_Q_NQTY] = {
	[BC_Q_NONE] = { "", 1, "", 1 },
	[BC_Q_COUNT] = { "", 1, "", 1 },
	[BC_Q_Z] = { "g", 1, "g", 1 },
	[BC_Q_PERCENT] = { "%", 0.01, "%", 0.01 },
	[BC_Q_LENGTH] = { "m", 1, "ft", FT_M },
	[BC_Q_SHORT] = { "mm", 1e-3, "in", IN_M },
	[BC_Q_MASS] = { "kg", 1, "lbm", 0.45359237 },
	[BC_Q_FORCE] = { "N", 1, "lbf", LBF_N },
	[BC_Q_PRESSURE] = { "kPa", 1e3, "psi", PSI_PA },
	[BC_Q_SPEED] = { "km/h", 1 / 3.6, "mph", 1609.344 / 3600 },
	[BC_Q_ACCEL] = { "m/s^2", 1, "ft/s^2", FT_M },
	[BC_Q_TIME] = { "s", 1, "s", 1 },
	[BC_Q_ENERGY] = { "kJ", 1e3, "ft*lbf", FT_M * LBF_N },
	[BC_Q_POWER] = { "kW", 1e3, "hp", 550 * FT_M * LBF_N },
	[BC_Q_GAIN] = { "N*m/MPa", 1e-6, "in*lbf/psi", IN_M * LBF_N / PSI_PA },
	[BC_Q_DRAG] = { "kg/m", 1, "lbf*s^2/ft^2", LBF_N / (FT_M * FT_M) },
	[BC_Q_VOLUME] = { "cm^3", 1e-6, "in^3", IN_M * IN_M * IN_M },
	[BC_Q_PRESS_PER_FORCE] = { "kPa/N", 1e3, "psi/lbf", PSI_PA / LBF_N },
	[BC_Q_ACCEL_PER_FORCE] = { "m/s^2/N", 1, "ft/s^2/lbf", FT_M / LBF_N },
	[BC_Q_TORQUE] = { "N*m", 1, "lbf*ft", LBF_N * FT_M },
	[BC_Q_TEMP] = { "degC", 1, "degF", 5.0 / 9 },      /* offsets: bc_qty_display */
	[BC_Q_HEAT] = { "kJ", 1e3, "BTU", BC_BTU_J }, /* heat (SPEC 4.16) */
};

double bc_qty_display(enum bc_qty q, enum bc_units u, double si_value)
{
	double per;

	bc_qty_unit(q, u, &per);
	if (q == BC_Q_TEMP) /* K to degC, or to degF: (K - 273.15) 9/5 + 32 */
		return u == BC_UNITS_US ? (si_value - 273.15) / per + 32 : si_value - 273.15;
	return si_value / per;
}

const char *bc_qty_unit(enum bc_qty q, enum bc_units u, double *si_per_unit)
{
	if (u == BC_UNITS_US) {
		*si_per_unit = qty_units[q].us_f;
		return qty_units[q].us;
	}
	*si_per_unit = qty_units[q].si_f;
	return qty_units[q].si;
}

/* The slow, obviously right way: the shortest of %.15g, %.16g, %.17g that
 * reads back as x, from p digits on. Kept for what the fast path cannot decide. */
static void fmt_double_slow(char *buf, size_t len, double x, int from)
{
	int p;

	for (p = from; p <= 17; p++) {
		snprintf(buf, len, "%.*g", p, x);
		if (strtod(buf, NULL) >= x && strtod(buf, NULL) <= x)
			return;
	}
}

/* Write the significant digits d[0..nd) with decimal exponent e as printf's
 * %.<p>g does (trailing zeros dropped). */
static void put_g(char *buf, size_t len, bool neg, const char *d, int nd, int e, int p)
{
	char out[48];
	int o = 0, i;

	while (nd > 1 && d[nd - 1] == '0')
		nd--;
	if (neg)
		out[o++] = '-';
	if (e < -4 || e >= p) {
		out[o++] = d[0];
		if (nd > 1) {
			out[o++] = '.';
			for (i = 1; i < nd; i++)
				out[o++] = d[i];
		}
		snprintf(out + o, sizeof out - (size_t)o, "e%c%02d", e < 0 ? '-' : '+', e < 0 ? -e : e);
	} else if (e >= 0) {
		for (i = 0; i <= e; i++)
			out[o++] = i < nd ? d[i] : '0';
		if (nd > e + 1) {
			out[o++] = '.';
			for (i = e + 1; i < nd; i++)
				out[o++] = d[i];
		}
		out[o] = '\0';
	} else {
		out[o++] = '0';
		out[o++] = '.';
		for (i = 0; i < -e - 1; i++)
			out[o++] = '0';
		for (i = 0; i < nd; i++)
			out[o++] = d[i];
		out[o] = '\0';
	}
	i = (int)strlen(out);
	if ((size_t)i >= len)
		i = len ? (int)len - 1 : 0;
	if (len) {
		memcpy(buf, out, (size_t)i);
		buf[i] = '\0';
	}
}

/* 10^k: exact from the table for 0 <= k <= 22, else pow. */
static double pow10_k(int k)
{
	static const double t[] = { 1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
				    1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22 };

	return k >= 0 && k <= 22 ? t[k] : pow(10, k);
}

/* Shortest of 15, 16 or 17 significant digits that reads back as x, with one
 * printf and no strtod on the common path. The 17-digit rounding S of x lies
 * within half a unit of its last digit from x; rounding S to p digits moves
 * it by a known number of those units, which is compared with half an ulp of
 * x (a quarter below a power of two). Ties in the dropped digits and cases
 * within the uncertainty go to the slow path. */
void bc_fmt_double(char *buf, size_t len, double x)
{
	char t[40], d[18], rd[18];
	int e, ex, p, i;
	double m, ulp_u;
	bool neg;

	if (!isfinite(x) || fabs(x) < DBL_MIN) {
		fmt_double_slow(buf, len, x, 15); /* 0, subnormals */
		return;
	}
	snprintf(t, sizeof t, "%.16e", x);
	neg = t[0] == '-';
	i = neg ? 1 : 0;
	d[0] = t[i];
	memcpy(d + 1, t + i + 2, 16);
	d[17] = '\0';
	e = atoi(t + i + 19);
	m = frexp(fabs(x), &ex);
	/* one ulp in units of S's last digit, 2^(ex-53) 10^(16-e), in two halves
	 * so that neither factor over- or underflows near the ends of the range */
	ulp_u = ldexp(1.0, ex - 53) * pow10_k((16 - e) / 2) * pow10_k((16 - e) - (16 - e) / 2);
	for (p = 15; p <= 16; p++) {
		int drop = 17 - p, r = 0, half = drop == 2 ? 50 : 5;
		double diff, h_lo = (m <= 0.5 ? 0.25 : 0.5) * ulp_u, h_hi = 0.5 * ulp_u;
		bool up;

		for (i = p; i < 17; i++)
			r = r * 10 + (d[i] - '0');
		if (r == half) {
			fmt_double_slow(buf, len, x, p);
			return;
		}
		up = r > half;
		diff = up ? (drop == 2 ? 100 : 10) - r : r;
		if (diff - 0.5 > h_hi * (1 + 1e-9))
			continue; /* p digits do not read back */
		if (!(diff + 0.5 < h_lo * (1 - 1e-9))) {
			fmt_double_slow(buf, len, x, p);
			return;
		}
		memcpy(rd, d, (size_t)p);
		if (up) {
			for (i = p - 1; i >= 0 && rd[i] == '9'; i--)
				rd[i] = '0';
			if (i >= 0) {
				rd[i]++;
			} else { /* 9.99..9 rounds to 10.0 */
				rd[0] = '1';
				e++;
			}
		}
		put_g(buf, len, neg, rd, p, e, p);
		return;
	}
	put_g(buf, len, neg, d, 17, e, 17);
}

/* A document is built once and freed once: its nodes and strings come from
 * 64 KiB chunks, not one malloc each (a 100,000-row table has a million). */
#define CHUNK_BYTES 65536

struct bc_chunk {
	struct bc_chunk *prev;
	size_t cap;
	max_align_t data[];
};

void bc_doc_init(struct bc_doc *d)
{
	memset(d, 0, sizeof *d);
	d->root.t = BC_O_OBJ;
}

void bc_doc_free(struct bc_doc *d)
{
	struct bc_chunk *c = d->chunks;

	while (c) {
		struct bc_chunk *prev = c->prev;

		free(c);
		c = prev;
	}
	bc_doc_init(d);
}

static void *arena(struct bc_doc *d, size_t n)
{
	size_t a = sizeof(max_align_t);
	struct bc_chunk *c = d->chunks;
	void *p;

	n = (n + a - 1) / a * a;
	if (!c || d->used + n > c->cap) {
		size_t cap = n > CHUNK_BYTES ? n : CHUNK_BYTES;

		c = malloc(sizeof *c + cap);
		if (!c)
			return NULL;
		c->prev = d->chunks;
		c->cap = cap;
		d->chunks = c;
		d->used = 0;
	}
	p = (char *)c->data + d->used;
	d->used += n;
	return p;
}

static char *dup_s(struct bc_doc *d, const char *s)
{
	size_t n = strlen(s) + 1;
	char *p = arena(d, n);

	if (p)
		memcpy(p, s, n);
	return p;
}

/* Keys repeat row after row: one copy per key text, found by the caller's
 * pointer and checked by content (a caller may reuse its buffer). */
const char *bc_doc_keep(struct bc_doc *d, const char *s)
{
	return dup_s(d, s);
}

static char *key_copy(struct bc_doc *d, const char *key)
{
	size_t h = ((size_t)(uintptr_t)key >> 3) % BC_KEY_CACHE;

	if (d->key_src[h] == key && strcmp(d->key_copy[h], key) == 0)
		return d->key_copy[h];
	d->key_copy[h] = dup_s(d, key);
	d->key_src[h] = d->key_copy[h] ? key : NULL;
	return d->key_copy[h];
}

static struct bc_onode *add(struct bc_doc *d, struct bc_onode *parent, enum bc_otype t,
			    const char *key, const char *label)
{
	struct bc_onode *n;

	if (!parent || d->oom)
		return NULL;
	n = arena(d, sizeof *n);
	if (n)
		memset(n, 0, sizeof *n);
	if (!n || (key && !(n->key = key_copy(d, key)))) {
		d->oom = true;
		return NULL;
	}
	n->t = (unsigned char)t;
	n->label = label ? label : key;
	if (t == BC_O_NUM)
		n->num = BC_NAN;
	if (parent->last)
		parent->last->next = n;
	else
		parent->child = n;
	parent->last = n;
	return n;
}

void bc_out_num(struct bc_doc *d, struct bc_onode *obj, const char *key, const char *label,
		enum bc_qty q, int prec, double si_value)
{
	struct bc_onode *n = add(d, obj, BC_O_NUM, key, label);

	if (n) {
		n->q = q;
		n->prec = prec;
		n->num = si_value;
	}
}

void bc_out_str(struct bc_doc *d, struct bc_onode *obj, const char *key, const char *label, const char *s)
{
	struct bc_onode *n = add(d, obj, BC_O_STR, key, label);

	if (n && s && !(n->str = dup_s(d, s)))
		d->oom = true;
}

void bc_out_bool(struct bc_doc *d, struct bc_onode *obj, const char *key, const char *label, bool b)
{
	struct bc_onode *n = add(d, obj, BC_O_BOOL, key, label);

	if (n)
		n->b = b;
}

struct bc_onode *bc_out_obj(struct bc_doc *d, struct bc_onode *obj, const char *key, const char *label)
{
	return add(d, obj, BC_O_OBJ, key, label);
}

void bc_out_json_only(struct bc_onode *obj)
{
	if (obj && obj->last)
		obj->last->json_only = true;
}

void bc_out_table_only(struct bc_onode *obj)
{
	if (obj && obj->last)
		obj->last->table_only = true;
}

struct bc_onode *bc_out_arr(struct bc_doc *d, struct bc_onode *obj, const char *key, const char *label)
{
	return add(d, obj, BC_O_ARR, key, label);
}

struct bc_onode *bc_out_row(struct bc_doc *d, struct bc_onode *arr)
{
	return add(d, arr, BC_O_OBJ, NULL, NULL);
}

/* ---- JSON ---- */

static void json_str(FILE *f, const char *s)
{
	const unsigned char *p = (const unsigned char *)(s ? s : "");

	fputc('"', f);
	for (; *p; p++) {
		if (*p == '"' || *p == '\\')
			fprintf(f, "\\%c", *p);
		else if (*p == '\n')
			fputs("\\n", f);
		else if (*p == '\t')
			fputs("\\t", f);
		else if (*p < 0x20 || *p == 0x7f)
			fprintf(f, "\\u%04x", *p);
		else
			fputc(*p, f);
	}
	fputc('"', f);
}

static void json_num(FILE *f, double x)
{
	char buf[40];

	if (!isfinite(x)) {
		fputs("null", f);
		return;
	}
	bc_fmt_double(buf, sizeof buf, x);
	fputs(buf, f);
}

/* The next node at or after c that JSON shows (not a table's own column). */
static const struct bc_onode *json_shown(const struct bc_onode *c)
{
	while (c && c->table_only)
		c = c->next;
	return c;
}

static void json_node(FILE *f, const struct bc_onode *n, int ind)
{
	const struct bc_onode *c;

	switch (n->t) {
	case BC_O_NUM: json_num(f, n->num); break;
	case BC_O_STR: if (n->str) json_str(f, n->str); else fputs("null", f); break;
	case BC_O_BOOL: fputs(n->b ? "true" : "false", f); break;
	case BC_O_OBJ:
	case BC_O_ARR:
		fputc(n->t == BC_O_OBJ ? '{' : '[', f);
		for (c = json_shown(n->child); c; c = json_shown(c->next)) {
			fprintf(f, "\n%*s", ind + 2, "");
			if (n->t == BC_O_OBJ) {
				json_str(f, c->key);
				fputs(": ", f);
			}
			json_node(f, c, ind + 2);
			if (json_shown(c->next))
				fputc(',', f);
		}
		if (json_shown(n->child))
			fprintf(f, "\n%*s", ind, "");
		fputc(n->t == BC_O_OBJ ? '}' : ']', f);
		break;
	}
}

/* ---- table and CSV ---- */

static void cell_text(char *buf, size_t len, const struct bc_onode *n, enum bc_units u, bool exact)
{
	double per;

	switch (n->t) {
	case BC_O_NUM:
		if (!isfinite(n->num)) {
			snprintf(buf, len, "%s", exact ? "" : "-");
		} else {
			bc_qty_unit(n->q, u, &per);
			if (exact)
				bc_fmt_double(buf, len, n->q == BC_Q_TEMP ? bc_qty_display(n->q, u, n->num) : n->num / per);
			else
				snprintf(buf, len, "%.*f", n->prec,
					 n->q == BC_Q_TEMP ? bc_qty_display(n->q, u, n->num) : n->num / per);
		}
		break;
	case BC_O_STR: snprintf(buf, len, "%s", n->str ? n->str : (exact ? "" : "-")); break;
	case BC_O_BOOL: snprintf(buf, len, "%s", n->b ? (exact ? "true" : "yes") : (exact ? "false" : "no")); break;
	default: snprintf(buf, len, "%s", "");
	}
}

static const char *unit_of(const struct bc_onode *n, enum bc_units u)
{
	double per;

	return n->t == BC_O_NUM ? bc_qty_unit(n->q, u, &per) : "";
}

#define CELL 96

/* The next node at or after c that tables and CSV show. */
static const struct bc_onode *shown(const struct bc_onode *c)
{
	while (c && c->json_only)
		c = c->next;
	return c;
}
#define FOR_SHOWN(c, first) for (c = shown(first); c; c = shown(c->next))

static void table_rows(FILE *f, const struct bc_onode *arr, enum bc_units u, int ind)
{
	const struct bc_onode *first = arr->child, *r, *c;
	size_t ncol = 0, i;
	size_t w[64];

	if (!first)
		return;
	FOR_SHOWN(c, first->child) {
		if (ncol == 64)
			break;
		w[ncol++] = 0;
	}
	for (i = 0, c = shown(first->child); i < ncol; i++, c = shown(c->next)) {
		size_t lu = strlen(unit_of(c, u)) + 2;

		w[i] = strlen(c->label);
		if (lu > 2 && lu > w[i])
			w[i] = lu;
	}
	for (r = first; r; r = r->next)
		for (i = 0, c = shown(r->child); c && i < ncol; i++, c = shown(c->next)) {
			char buf[CELL];

			cell_text(buf, sizeof buf, c, u, false);
			if (strlen(buf) > w[i])
				w[i] = strlen(buf);
		}
	fprintf(f, "%*s", ind, "");
	for (i = 0, c = shown(first->child); i < ncol; i++, c = shown(c->next))
		fprintf(f, "%s%*s", i ? "  " : "", (int)w[i], c->label);
	fprintf(f, "\n%*s", ind, "");
	for (i = 0, c = shown(first->child); i < ncol; i++, c = shown(c->next)) {
		char ub[64];
		const char *us = unit_of(c, u);

		if (*us)
			snprintf(ub, sizeof ub, "[%s]", us);
		else
			ub[0] = '\0';
		fprintf(f, "%s%*s", i ? "  " : "", (int)w[i], ub);
	}
	fputc('\n', f);
	for (r = first; r; r = r->next) {
		fprintf(f, "%*s", ind, "");
		for (i = 0, c = shown(r->child); c && i < ncol; i++, c = shown(c->next)) {
			char buf[CELL];

			cell_text(buf, sizeof buf, c, u, false);
			fprintf(f, "%s%*s", i ? "  " : "", (int)w[i], buf);
		}
		fputc('\n', f);
	}
}

static void table_obj(FILE *f, const struct bc_onode *obj, enum bc_units u, int ind)
{
	const struct bc_onode *c;
	size_t lw = 0;

	FOR_SHOWN(c, obj->child)
		if (c->t != BC_O_OBJ && c->t != BC_O_ARR && strlen(c->label) > lw)
			lw = strlen(c->label);
	/* Scalars first, then the nested objects and tables. */
	FOR_SHOWN(c, obj->child) {
		char buf[CELL];

		if (c->t == BC_O_OBJ || c->t == BC_O_ARR)
			continue;
		{
			const char *us = unit_of(c, u);

			cell_text(buf, sizeof buf, c, u, false);
			fprintf(f, "%*s%-*s  %s%s%s\n", ind, "", (int)lw, c->label, buf,
				*us && c->t == BC_O_NUM && isfinite(c->num) ? " " : "",
				c->t == BC_O_NUM && isfinite(c->num) ? us : "");
		}
	}
	FOR_SHOWN(c, obj->child) {
		if (c->t == BC_O_OBJ) {
			fprintf(f, "\n%*s%s\n", ind, "", c->label);
			table_obj(f, c, u, ind + 2);
		} else if (c->t == BC_O_ARR) {
			fprintf(f, "\n%*s%s\n", ind, "", c->label);
			if (c->child && c->child->t == BC_O_OBJ)
				table_rows(f, c, u, ind + 2);
		}
	}
}

static void csv_field(FILE *f, const char *s)
{
	if (strpbrk(s, ",\"\r\n")) {
		fputc('"', f);
		for (; *s; s++) {
			if (*s == '"')
				fputc('"', f);
			fputc(*s, f);
		}
		fputc('"', f);
	} else {
		fputs(s, f);
	}
}

static void csv_head(FILE *f, const struct bc_onode *c, enum bc_units u, const char *prefix)
{
	char h[256];
	const char *us = unit_of(c, u);

	if (*us)
		snprintf(h, sizeof h, "%s%s [%s]", prefix, c->key, us);
	else
		snprintf(h, sizeof h, "%s%s", prefix, c->key);
	csv_field(f, h);
}

static void csv_table(FILE *f, const struct bc_onode *arr, enum bc_units u)
{
	const struct bc_onode *r, *c;

	if (!arr->child || arr->child->t != BC_O_OBJ)
		return;
	FOR_SHOWN(c, arr->child->child) {
		csv_head(f, c, u, "");
		fputs(shown(c->next) ? "," : "\r\n", f);
	}
	for (r = arr->child; r; r = r->next)
		FOR_SHOWN(c, r->child) {
			char buf[CELL];

			cell_text(buf, sizeof buf, c, u, true);
			csv_field(f, buf);
			fputs(shown(c->next) ? "," : "\r\n", f);
		}
}

static int csv_tables(FILE *f, const struct bc_onode *obj, enum bc_units u, int done)
{
	const struct bc_onode *c;

	FOR_SHOWN(c, obj->child) {
		if (c->t == BC_O_ARR && c->child && c->child->t == BC_O_OBJ) {
			if (done++)
				fputs("\r\n", f);
			csv_table(f, c, u);
		} else if (c->t == BC_O_OBJ) {
			done = csv_tables(f, c, u, done);
		}
	}
	return done;
}

/* A command without a row table: its scalars as one row, nested keys dotted. */
static void csv_scalars(FILE *f, const struct bc_onode *obj, enum bc_units u, const char *prefix,
			bool head, int *first)
{
	const struct bc_onode *c;
	char pre[128];

	FOR_SHOWN(c, obj->child) {
		if (c->t == BC_O_ARR)
			continue;
		if (c->t == BC_O_OBJ) {
			snprintf(pre, sizeof pre, "%s%s.", prefix, c->key);
			csv_scalars(f, c, u, pre, head, first);
			continue;
		}
		if (!*first)
			fputc(',', f);
		*first = 0;
		if (head) {
			csv_head(f, c, u, prefix);
		} else {
			char buf[CELL];

			cell_text(buf, sizeof buf, c, u, true);
			csv_field(f, buf);
		}
	}
}

int bc_doc_write(FILE *f, const struct bc_doc *d, enum bc_format fmt, enum bc_units u)
{
	int first;

	if (d->oom)
		return -1;
	switch (fmt) {
	case BC_FMT_JSON:
		json_node(f, &d->root, 0);
		fputc('\n', f);
		break;
	case BC_FMT_TABLE:
		table_obj(f, &d->root, u, 0);
		break;
	case BC_FMT_CSV:
		if (csv_tables(f, &d->root, u, 0) == 0) {
			first = 1;
			csv_scalars(f, &d->root, u, "", true, &first);
			fputs("\r\n", f);
			first = 1;
			csv_scalars(f, &d->root, u, "", false, &first);
			fputs("\r\n", f);
		}
		break;
	}
	return 0;
}
