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
	if (fabs(x) < 1e15 && !(nearbyint(x) - x < 0) && !(nearbyint(x) - x > 0)) {
		/* a whole number below 10^15 (a grid's pascals, a count): its
		 * digits are exact, and %g would print them all (p >= 15) */
		long long k = (long long)x;
		char r[24];
		int n = 0, o = 0;
		unsigned long long u = k < 0 ? 0ULL - (unsigned long long)k : (unsigned long long)k;

		do
			r[n++] = (char)('0' + (int)(u % 10));
		while ((u /= 10) != 0);
		if (k < 0 && len > 1)
			buf[o++] = '-';
		while (n > 0 && (size_t)o + 1 < len)
			buf[o++] = r[--n];
		if (len)
			buf[o] = '\0';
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

struct bc_onode *bc_out_graft(struct bc_doc *d, struct bc_onode *obj, const char *key, const char *label,
			      const struct bc_doc *src)
{
	struct bc_onode *n = bc_out_obj(d, obj, key, label);

	if (n) {
		n->child = src->root.child;
		n->last = src->root.last;
	}
	return n;
}

void bc_out_grid(struct bc_onode *obj)
{
	if (obj && obj->last)
		obj->last->grid = true;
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

/* A newline and ind spaces (no printf per member: a 100,000-row JSON has
 * millions). */
static void indent(FILE *f, int ind)
{
	static const char sp[] = "                                                                ";

	fputc('\n', f);
	while (ind > 0) {
		int k = ind < (int)sizeof sp - 1 ? ind : (int)sizeof sp - 1;

		fwrite(sp, 1, (size_t)k, f);
		ind -= k;
	}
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
			indent(f, ind + 2);
			if (n->t == BC_O_OBJ) {
				json_str(f, c->key);
				fputs(": ", f);
			}
			json_node(f, c, ind + 2);
			if (json_shown(c->next))
				fputc(',', f);
		}
		if (json_shown(n->child))
			indent(f, ind);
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

/* ---- flattening (SPEC 4.18): one table of records for CSV and --table ---- */

/* Per-axle arrays: column groups in a record, never tables of their own. */
static bool group_key(const char *k)
{
	return k && (strcmp(k, "axles") == 0 || strcmp(k, "couplings") == 0 || strcmp(k, "units") == 0 ||
		     strcmp(k, "lock_order") == 0);
}

/* dst = a b c, cut at BC_TABLE_NAME_MAX - 1 bytes. */
static void keycat(char *dst, const char *a, const char *b, const char *c)
{
	const char *parts[3] = { a, b, c };
	size_t n = 0, i, k;

	for (i = 0; i < 3; i++)
		for (k = 0; parts[i] && parts[i][k] && n + 1 < BC_TABLE_NAME_MAX; k++)
			dst[n++] = parts[i][k];
	dst[n] = '\0';
}

enum { FK_NODE, FK_JOIN, FK_NAMES, FK_LEAD };

struct fcol {
	char *key;
	const char *label;
	const char *lead_arr; /* FK_LEAD: the enclosing array's key */
	unsigned char q, kind;
	signed char prec;
};

struct flat {
	const struct bc_doc *d;
	struct fcol *col;
	size_t ncol, cap, hint;
	const struct bc_onode **cell;
	bool collect, oom;
	bool json_view; /* the members JSON holds (the report's tables) */
};

/* A member tables and CSV show; a per-axle array the JSON holds alone joins
 * them in a file of the axles form. */
static bool flat_member(const struct flat *F, const struct bc_onode *c)
{
	if (F->json_view && c->table_only)
		return false;
	if (!c->json_only || (F->json_view && !(c->t == BC_O_ARR && group_key(c->key))))
		return true;
	return F->d->axle_groups && c->t == BC_O_ARR && group_key(c->key);
}

/* An element's naming member: its `name`, else its first member, a string. */
static const struct bc_onode *naming(const struct bc_onode *el)
{
	const struct bc_onode *c;

	if (el->t != BC_O_OBJ)
		return NULL;
	for (c = el->child; c; c = c->next)
		if (c->key && strcmp(c->key, "name") == 0)
			return c->t == BC_O_STR && c->str ? c : NULL;
	c = el->child;
	return c && c->t == BC_O_STR && c->str ? c : NULL;
}

static void flat_emit(struct flat *F, const char *key, const struct bc_onode *n, int kind, const char *lead_arr)
{
	size_t i, n_key;

	if (F->oom)
		return;
	if (F->hint < F->ncol && strcmp(F->col[F->hint].key, key) == 0) {
		i = F->hint;
	} else {
		for (i = 0; i < F->ncol; i++)
			if (strcmp(F->col[i].key, key) == 0)
				break;
	}
	if (i == F->ncol) {
		struct fcol *fc;
		const struct bc_onode *q = kind == FK_JOIN && n->t == BC_O_ARR && n->child ? n->child : n;

		if (!F->collect)
			return;
		if (F->ncol == F->cap) {
			size_t cap = F->cap ? 2 * F->cap : 32;
			struct fcol *nc = realloc(F->col, cap * sizeof *nc);

			if (!nc) {
				F->oom = true;
				return;
			}
			F->col = nc;
			F->cap = cap;
		}
		fc = &F->col[F->ncol];
		n_key = strlen(key) + 1;
		fc->key = malloc(n_key);
		if (!fc->key) {
			F->oom = true;
			return;
		}
		memcpy(fc->key, key, n_key);
		fc->label = strchr(key, '.') || kind == FK_LEAD ? NULL : n->label;
		fc->lead_arr = lead_arr;
		fc->kind = (unsigned char)kind;
		fc->q = q->t == BC_O_NUM ? q->q : BC_Q_NONE;
		fc->prec = q->prec;
		F->ncol++;
	}
	F->hint = i + 1;
	if (!F->collect)
		F->cell[i] = n;
}

/* A record's members under prefix: scalars, objects as dotted keys, per-axle
 * arrays as column groups, plain arrays joined; other arrays of objects are
 * tables of their own. */
static void flat_obj(struct flat *F, const struct bc_onode *obj, const char *prefix, bool root,
		     const struct bc_onode *skip)
{
	const struct bc_onode *c;
	char kbuf[BC_TABLE_NAME_MAX];
	const char *key;

	for (c = obj->child; c; c = c->next) {
		if (c == skip || !flat_member(F, c) || !c->key)
			continue;
		/* a row's own members (no prefix) are their keys: no copy per cell */
		key = prefix[0] ? (keycat(kbuf, prefix, c->key, NULL), kbuf) : c->key;
		if (c->t == BC_O_OBJ) {
			char pre[BC_TABLE_NAME_MAX];

			keycat(pre, key, ".", NULL);
			flat_obj(F, c, pre, false, NULL);
		} else if (c->t == BC_O_ARR) {
			const struct bc_onode *el;

			if (!c->child) {
				if (!root && !group_key(c->key))
					flat_emit(F, key, c, FK_JOIN, NULL);
			} else if (c->child->t != BC_O_OBJ) {
				flat_emit(F, key, c, FK_JOIN, NULL);
			} else if (strcmp(c->key, "lock_order") == 0) {
				flat_emit(F, key, c, FK_NAMES, NULL);
			} else if (group_key(c->key) && !(root && F->d->axles_table && strcmp(c->key, "axles") == 0)) {
				for (el = c->child; el; el = el->next) {
					const struct bc_onode *nm = naming(el);
					char pre[BC_TABLE_NAME_MAX];

					if (!nm)
						continue;
					keycat(pre, key, ".", nm->str);
					keycat(pre, pre, ".", NULL);
					flat_obj(F, el, pre, false, nm);
				}
			}
		} else {
			flat_emit(F, key, c, FK_NODE, NULL);
		}
	}
}

#define FLAT_DEPTH 8

struct flat_lead {
	const char *arr;
	const struct bc_onode *name;
};

typedef void (*flat_row_fn)(struct flat *F, const struct bc_onode *row, const struct flat_lead *lead, int nlead,
			    void *ctx);

static const struct bc_onode *member(const struct flat *F, const struct bc_onode *obj, const char *key, size_t n)
{
	const struct bc_onode *c;

	for (c = obj->child; c; c = c->next)
		if (c->key && flat_member(F, c) && strlen(c->key) == n && strncmp(c->key, key, n) == 0)
			return c;
	return NULL;
}

/* Visit the rows of the table at path (dotted, no indices) under obj; each
 * enclosing array's element gives a leading naming column. 1 when the path
 * names an array of objects (or an empty array), 0 otherwise. */
static int flat_walk(struct flat *F, const struct bc_onode *obj, const char *path, struct flat_lead *lead, int nlead,
		     flat_row_fn fn, void *ctx)
{
	const char *dot = strchr(path, '.');
	size_t n = dot ? (size_t)(dot - path) : strlen(path);
	const struct bc_onode *m = member(F, obj, path, n), *el;
	int found = 0;

	if (!m || n == 0)
		return 0;
	if (!dot) {
		if (m->t != BC_O_ARR || (m->child && m->child->t != BC_O_OBJ))
			return 0;
		for (el = m->child; fn && el; el = el->next)
			fn(F, el, lead, nlead, ctx);
		return 1;
	}
	if (m->t == BC_O_OBJ)
		return flat_walk(F, m, dot + 1, lead, nlead, fn, ctx);
	if (m->t != BC_O_ARR || nlead >= FLAT_DEPTH)
		return 0;
	if (!m->child) {
		/* an empty enclosing array: the path exists when the caller says so */
		return 0;
	}
	if (m->child->t != BC_O_OBJ)
		return 0;
	for (el = m->child; el; el = el->next) {
		lead[nlead].arr = m->key;
		lead[nlead].name = naming(el);
		if (lead[nlead].name)
			found |= flat_walk(F, el, dot + 1, lead, nlead + 1, fn, ctx);
	}
	return found;
}

static void flat_row(struct flat *F, const struct bc_onode *row, const struct flat_lead *lead, int nlead, void *ctx)
{
	int i;

	(void)ctx;
	F->hint = 0;
	for (i = 0; i < nlead; i++) {
		char key[BC_TABLE_NAME_MAX];

		keycat(key, "\001", lead[i].name->key, NULL);
		flat_emit(F, key, lead[i].name, FK_LEAD, lead[i].arr);
	}
	flat_obj(F, row, "", false, NULL);
}

static bool is_summary(const char *name)
{
	return !name || strcmp(name, "summary") == 0;
}

/* Collect the columns of the named table (the union over its rows, in
 * first-seen order). 0, or -1 when name is no table. */
static int flat_collect(struct flat *F, const struct bc_doc *d, const char *name)
{
	struct flat_lead lead[FLAT_DEPTH];

	memset(F, 0, sizeof *F);
	F->d = d;
	F->collect = true;
	if (is_summary(name)) {
		flat_obj(F, &d->root, "", true, NULL);
		return 0;
	}
	return flat_walk(F, &d->root, name, lead, 0, flat_row, NULL) ? 0 : -1;
}

static void flat_free(struct flat *F)
{
	size_t i;

	for (i = 0; i < F->ncol; i++)
		free(F->col[i].key);
	free(F->col);
	free(F->cell);
}

/* A column's heading key: a leading naming column is its member's key, or
 * ARRAY.KEY when the table has a column of that name. */
static const char *flat_key(const struct flat *F, size_t i, char *buf, size_t len)
{
	const struct fcol *fc = &F->col[i];
	size_t j;

	if (fc->kind != FK_LEAD)
		return fc->key;
	for (j = 0; j < F->ncol; j++)
		if (F->col[j].kind != FK_LEAD && strcmp(F->col[j].key, fc->key + 1) == 0) {
			snprintf(buf, len, "%s.%s", fc->lead_arr, fc->key + 1);
			return buf;
		}
	return fc->key + 1;
}

static const char *flat_unit(const struct fcol *fc, enum bc_units u)
{
	double per;

	return fc->q != BC_Q_NONE ? bc_qty_unit((enum bc_qty)fc->q, u, &per) : "";
}

/* A grid coordinate in a column of its grid unit or a power-of-ten multiple
 * of it shows the decimal itself: the converted double read back to 15
 * digits (the grids' decimals have fewer), when that is nearer than 1e-12. */
static void grid_text(char *buf, size_t len, double grid_unit_si, const struct bc_onode *n, enum bc_units u)
{
	double per, r, x, y;
	char b15[40];
	int k;
	const char *c;
	int digits = 0;

	/* a short decimal is already the grid's (the noise has 16-17 digits) */
	for (c = buf; *c && *c != 'e'; c++)
		digits += *c >= '0' && *c <= '9';
	if (digits <= 15)
		return;
	bc_qty_unit((enum bc_qty)n->q, u, &per);
	if (n->q == BC_Q_TEMP)
		return;
	r = grid_unit_si / per;
	k = (int)floor(log10(r) + 0.5);
	if (!(fabs(r / pow(10, k) - 1) <= 1e-12))
		return;
	x = n->num / per;
	snprintf(b15, sizeof b15, "%.15g", x);
	y = strtod(b15, NULL);
	if (fabs(y - x) <= 1e-12 * fabs(x))
		bc_fmt_double(buf, len, y);
}

static void flat_cell(const struct flat *F, char *buf, size_t len, const struct fcol *fc, const struct bc_onode *n,
		      enum bc_units u, bool exact)
{
	const struct bc_onode *e;
	size_t o = 0;

	buf[0] = '\0';
	if (!n) {
		snprintf(buf, len, "%s", exact ? "" : "-");
		return;
	}
	switch (fc->kind) {
	case FK_JOIN:
	case FK_NAMES:
		for (e = n->child; e && o + 1 < len; e = e->next) {
			char one[CELL];
			const struct bc_onode *nm = fc->kind == FK_NAMES ? naming(e) : e;

			if (!nm)
				continue;
			cell_text(one, sizeof one, nm, u, exact);
			o += (size_t)snprintf(buf + o, len - o, "%s%s", o ? ";" : "", one);
			if (o >= len)
				o = len - 1;
		}
		break;
	default: cell_text(buf, len, n, u, exact);
		if (exact && n->grid && n->t == BC_O_NUM && isfinite(n->num) && F->d->grid_unit_si > 0)
			grid_text(buf, len, F->d->grid_unit_si, n, u);
	}
}

struct flat_out {
	FILE *f;
	enum bc_units u;
	bool csv;
	size_t *w; /* table: column widths, or NULL while measuring */
	size_t *wm;
};

#define FLAT_CELL 1024

static void flat_print(struct flat *F, struct flat_out *o)
{
	size_t i;

	for (i = 0; i < F->ncol; i++) {
		char buf[FLAT_CELL];

		flat_cell(F, buf, sizeof buf, &F->col[i], F->cell[i], o->u, o->csv);
		if (o->csv) {
			csv_field(o->f, buf);
			fputs(i + 1 < F->ncol ? "," : "\r\n", o->f);
		} else if (o->wm) {
			if (strlen(buf) > o->wm[i])
				o->wm[i] = strlen(buf);
		} else {
			fprintf(o->f, "%s%*s", i ? "  " : "", (int)o->w[i], buf);
			if (i + 1 == F->ncol)
				fputc('\n', o->f);
		}
	}
}

static void flat_put(struct flat *F, const struct bc_onode *row, const struct flat_lead *lead, int nlead, void *ctx)
{
	memset(F->cell, 0, F->ncol * sizeof *F->cell);
	flat_row(F, row, lead, nlead, NULL);
	flat_print(F, ctx);
}

/* The rows of the table, or the summary: the root's members as one record
 * (its per-axle arrays as column groups). */
static void flat_body(struct flat *F, const struct bc_doc *d, const char *name, struct flat_out *o)
{
	struct flat_lead lead[FLAT_DEPTH];

	F->collect = false;
	if (is_summary(name)) {
		memset(F->cell, 0, F->ncol * sizeof *F->cell);
		F->hint = 0;
		flat_obj(F, &d->root, "", true, NULL);
		flat_print(F, o);
	} else {
		flat_walk(F, &d->root, name, lead, 0, flat_put, o);
	}
}

/* CSV (RFC 4180) or, with --table, the aligned table of one flattened table. */
static int flat_write(FILE *f, const struct bc_doc *d, const char *name, enum bc_units u, bool csv)
{
	struct flat F;
	struct flat_out o = { f, u, csv, NULL, NULL };
	size_t i;
	char kb[BC_TABLE_NAME_MAX];

	if (flat_collect(&F, d, name) != 0 || F.oom) {
		bool oom = F.oom;

		flat_free(&F);
		return oom ? -1 : 0;
	}
	F.cell = calloc(F.ncol ? F.ncol : 1, sizeof *F.cell);
	if (!F.cell) {
		flat_free(&F);
		return -1;
	}
	if (csv) {
		for (i = 0; i < F.ncol; i++) {
			char h[BC_TABLE_NAME_MAX + 64];
			const char *us = flat_unit(&F.col[i], u);

			snprintf(h, sizeof h, *us ? "%s [%s]" : "%s", flat_key(&F, i, kb, sizeof kb), us);
			csv_field(f, h);
			fputs(i + 1 < F.ncol ? "," : "\r\n", f);
		}
		flat_body(&F, d, name, &o);
	} else if (F.ncol) {
		size_t *w = calloc(F.ncol, sizeof *w);

		if (!w) {
			flat_free(&F);
			return -1;
		}
		for (i = 0; i < F.ncol; i++) {
			const char *lb = F.col[i].label ? F.col[i].label : flat_key(&F, i, kb, sizeof kb);
			size_t lu = strlen(flat_unit(&F.col[i], u)) + 2;

			w[i] = strlen(lb) > (lu > 2 ? lu : 0) ? strlen(lb) : lu;
		}
		o.wm = w;
		flat_body(&F, d, name, &o);
		o.wm = NULL;
		o.w = w;
		for (i = 0; i < F.ncol; i++)
			fprintf(f, "%s%*s", i ? "  " : "",  (int)w[i],
				F.col[i].label ? F.col[i].label : flat_key(&F, i, kb, sizeof kb));
		fputc('\n', f);
		for (i = 0; i < F.ncol; i++) {
			char ub[64];
			const char *us = flat_unit(&F.col[i], u);

			snprintf(ub, sizeof ub, *us ? "[%s]" : "%s", us);
			fprintf(f, "%s%*s", i ? "  " : "", (int)w[i], ub);
		}
		fputc('\n', f);
		flat_body(&F, d, name, &o);
		free(w);
	}
	flat_free(&F);
	return 0;
}

bool bc_doc_has_table(const struct bc_doc *d, const char *name)
{
	struct flat F;
	int rc;

	if (is_summary(name))
		return true;
	if (strlen(name) >= BC_TABLE_NAME_MAX)
		return false;
	rc = flat_collect(&F, d, name);
	flat_free(&F);
	return rc == 0;
}

static void names_add(char *buf, size_t len, const char *path)
{
	size_t n = strlen(buf);
	const char *p;

	/* each path once */
	for (p = buf; (p = strstr(p, path)) != NULL; p += strlen(path))
		if ((p == buf || p[-1] == ' ') && (p[strlen(path)] == ',' || p[strlen(path)] == '\0'))
			return;
	if (n + 1 < len)
		snprintf(buf + n, len - n, "%s%s", n ? ", " : "", path);
}

static void names_walk(const struct bc_doc *d, const struct bc_onode *obj, const char *prefix, bool root, char *buf,
		       size_t len)
{
	const struct bc_onode *c, *el;
	char path[BC_TABLE_NAME_MAX];

	for (c = obj->child; c; c = c->next) {
		if (c->json_only || !c->key || (c->t != BC_O_ARR && c->t != BC_O_OBJ))
			continue;
		keycat(path, prefix, c->key, NULL);
		if (c->t == BC_O_OBJ) {
			char pre[BC_TABLE_NAME_MAX];

			keycat(pre, path, ".", NULL);
			names_walk(d, c, pre, root, buf, len);
			continue;
		}
		if (c->child && c->child->t != BC_O_OBJ)
			continue;
		if (group_key(c->key) && !root)
			continue;
		names_add(buf, len, path);
		for (el = c->child; el; el = el->next)
			if (naming(el)) {
				char pre[BC_TABLE_NAME_MAX];

				keycat(pre, path, ".", NULL);
				names_walk(d, el, pre, false, buf, len);
			}
	}
}

void bc_doc_table_names(const struct bc_doc *d, char *buf, size_t len)
{
	if (!len)
		return;
	buf[0] = '\0';
	names_walk(d, &d->root, "", true, buf, len);
	names_add(buf, len, "summary");
}

int bc_doc_write(FILE *f, const struct bc_doc *d, enum bc_format fmt, enum bc_units u)
{
	const char *name = d->pick ? d->pick : d->main_table ? d->main_table : "rows";

	if (d->oom)
		return -1;
	switch (fmt) {
	case BC_FMT_JSON:
		json_node(f, &d->root, 0);
		fputc('\n', f);
		break;
	case BC_FMT_TABLE:
		if (d->pick)
			return flat_write(f, d, d->pick, u, false);
		table_obj(f, &d->root, u, 0);
		break;
	case BC_FMT_CSV:
		if (!is_summary(name) && !bc_doc_has_table(d, name))
			name = NULL;
		return flat_write(f, d, name, u, true);
	case BC_FMT_HTML: return -1; /* the report writes its own */
	}
	return 0;
}

/* ---- flattened tables for other writers (the report's HTML) ---- */

struct bc_ftable {
	struct flat F;
};

bool bc_doc_is_table(const struct bc_doc *d, const struct bc_onode *arr, bool at_root)
{
	if (arr->t != BC_O_ARR || (arr->child && arr->child->t != BC_O_OBJ) || !arr->key)
		return false;
	if (!group_key(arr->key))
		return true;
	/* per-axle arrays are column groups, but show's axles are its table */
	return at_root && d->axles_table && strcmp(arr->key, "axles") == 0;
}

struct bc_ftable *bc_ftable_open(const struct bc_doc *d, const struct bc_onode *n, bool root)
{
	struct bc_ftable *t = calloc(1, sizeof *t);
	const struct bc_onode *el;

	if (!t)
		return NULL;
	t->F.d = d;
	t->F.json_view = true;
	t->F.collect = true;
	if (n->t == BC_O_OBJ) {
		flat_obj(&t->F, n, "", root, NULL);
	} else {
		for (el = n->child; el; el = el->next) {
			t->F.hint = 0;
			if (el->t == BC_O_OBJ)
				flat_obj(&t->F, el, "", false, NULL);
		}
	}
	t->F.collect = false;
	t->F.cell = calloc(t->F.ncol ? t->F.ncol : 1, sizeof *t->F.cell);
	if (!t->F.cell || t->F.oom) {
		bc_ftable_close(t);
		return NULL;
	}
	return t;
}

size_t bc_ftable_ncol(const struct bc_ftable *t)
{
	return t->F.ncol;
}

const char *bc_ftable_key(const struct bc_ftable *t, size_t i)
{
	return t->F.col[i].key;
}

const char *bc_ftable_unit(const struct bc_ftable *t, size_t i, enum bc_units u)
{
	return flat_unit(&t->F.col[i], u);
}

void bc_ftable_fill(struct bc_ftable *t, const struct bc_onode *row, bool root)
{
	memset(t->F.cell, 0, t->F.ncol * sizeof *t->F.cell);
	t->F.hint = 0;
	flat_obj(&t->F, row, "", root, NULL);
}

enum bc_fcell bc_ftable_cell(const struct bc_ftable *t, size_t i, enum bc_units u, char *text, size_t tl, char *value,
			     size_t vl)
{
	const struct fcol *fc = &t->F.col[i];
	const struct bc_onode *n = t->F.cell[i];

	flat_cell(&t->F, text, tl, fc, n, u, false);
	value[0] = '\0';
	if (!n)
		return BC_FC_NULL;
	if (fc->kind != FK_NODE) {
		flat_cell(&t->F, value, vl, fc, n, u, true);
		return BC_FC_TEXT;
	}
	switch (n->t) {
	case BC_O_NUM:
		if (!isfinite(n->num))
			return BC_FC_NULL;
		bc_fmt_double(value, vl, n->num);
		return BC_FC_NUM;
	case BC_O_BOOL: snprintf(value, vl, "%s", n->b ? "true" : "false"); return BC_FC_BOOL;
	case BC_O_STR:
		if (!n->str)
			return BC_FC_NULL;
		snprintf(value, vl, "%s", n->str);
		return BC_FC_TEXT;
	default: return BC_FC_NULL;
	}
}

void bc_ftable_close(struct bc_ftable *t)
{
	if (!t)
		return;
	flat_free(&t->F);
	free(t);
}
