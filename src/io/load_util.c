/* The loader's key helpers: types, known keys, quantities with their ranges. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "units.h"
#include "vehicle_load_int.h"

int bc_ld_want_type(const struct bc_ynode *n, enum bc_ytype t, const char *what, struct bc_err *e)
{
	if (n->type == t)
		return 0;
	bc_err_at(e, &n->pos, "%s: expected %s, got %s", what, bc_ytree_type_name(t),
		  bc_ytree_type_name(n->type));
	return -1;
}

/* Unknown keys (with a hint) and keys given twice. */
int bc_ld_check_keys(const struct bc_ynode *map, const char *ctx, const char *const *keys, size_t nk,
		     struct bc_err *e)
{
	unsigned char seen[64] = { 0 };
	const struct bc_ynode *c;
	size_t i;

	if (nk > sizeof seen) {
		bc_err_at(e, &map->pos, "%s: internal error: too many keys to check", ctx);
		return -1;
	}
	for (c = map->child; c; c = c->next) {
		for (i = 0; i < nk; i++)
			if (strcmp(c->key, keys[i]) == 0)
				break;
		if (i == nk) {
			const char *hint = bc_did_you_mean(c->key, keys, nk);

			if (hint)
				bc_err_at(e, &c->key_pos, "unknown key '%s' in %s (did you mean '%s'?)",
					  c->key, ctx, hint);
			else
				bc_err_at(e, &c->key_pos, "unknown key '%s' in %s", c->key, ctx);
			return -1;
		}
		if (seen[i]) {
			bc_err_at(e, &c->key_pos, "key '%s' given twice in %s", c->key, ctx);
			return -1;
		}
		seen[i] = 1;
	}
	return 0;
}

int bc_ld_scalar_of(const struct bc_ynode *n, struct bc_err *e)
{
	return bc_ld_want_type(n, BC_Y_SCALAR, n->key ? n->key : "value", e);
}

int bc_ld_node_qty(const struct bc_ynode *n, struct bc_dim dim, unsigned flags, double *out,
		   struct bc_err *e)
{
	return bc_ld_item_qty(n, n->key ? n->key : "value", dim, flags, out, e);
}

int bc_ld_item_qty(const struct bc_ynode *n, const char *ctx, struct bc_dim dim, unsigned flags, double *out,
		   struct bc_err *e)
{
	char why[256];

	if (bc_ld_scalar_of(n, e))
		return -1;
	if (bc_quantity_parse(n->value, dim, flags, out, why, sizeof why) != 0) {
		bc_err_at(e, &n->pos, "%s: %s", ctx, why);
		return -1;
	}
	return 0;
}


int bc_ld_check_range(const struct bc_ynode *n, double x, enum range r, struct bc_err *e)
{
	const char *need = NULL;

	switch (r) {
	case R_ANY: break;
	case R_POS: if (!(x > 0)) need = "must be > 0"; break;
	case R_NONNEG: if (!(x >= 0)) need = "must be >= 0"; break;
	case R_UNIT_OPEN: if (!(x > 0 && x < 1)) need = "must lie in (0, 1)"; break;
	case R_UNIT_OPEN_SIGNED: if (!(x > -1 && x < 1)) need = "must lie in (-1, 1)"; break;
	case R_UNIT_CLOSED: if (!(x >= 0 && x <= 1)) need = "must lie in [0, 1]"; break;
	case R_GE1: if (!(x >= 1)) need = "must be >= 1"; break;
	case R_GT1: if (!(x > 1)) need = "must be > 1"; break;
	}
	if (!need)
		return 0;
	bc_err_at(e, &n->pos, "%s %s (got '%s')", n->key ? n->key : "value", need, n->value);
	return -1;
}

/* A quantity key of a map: absent -> *out = dflt unless required. */
int bc_ld_get_qty(const struct bc_ynode *map, const char *ctx, const char *key, struct bc_dim dim,
		  unsigned flags, enum range r, bool required, double dflt, double *out,
		  struct bc_err *e)
{
	const struct bc_ynode *n = bc_ytree_get(map, key);

	if (!n) {
		if (required) {
			bc_err_at(e, &map->pos, "%s: missing key '%s'", ctx, key);
			return -1;
		}
		*out = dflt;
		return 0;
	}
	if (bc_ld_node_qty(n, dim, flags, out, e))
		return -1;
	return bc_ld_check_range(n, *out, r, e);
}

int bc_ld_get_int(const struct bc_ynode *map, const char *key, long lo, long hi, long dflt, int *out,
		  struct bc_err *e)
{
	const struct bc_ynode *n = bc_ytree_get(map, key);
	char *end;
	long x;

	if (!n) {
		*out = (int)dflt;
		return 0;
	}
	if (bc_ld_scalar_of(n, e))
		return -1;
	errno = 0;
	x = strtol(n->value, &end, 10);
	if (!n->value[0] || *end || errno || n->value[0] == ' ' || n->value[0] == '+') {
		bc_err_at(e, &n->pos, "%s: expected a whole number, got '%.40s'", key, n->value);
		return -1;
	}
	if (x < lo || x > hi) {
		bc_err_at(e, &n->pos, "%s must lie in [%ld, %ld] (got %ld)", key, lo, hi, x);
		return -1;
	}
	*out = (int)x;
	return 0;
}

int bc_ld_get_map(const struct bc_ynode *map, const char *key, const struct bc_ynode **out,
		  struct bc_err *e)
{
	const struct bc_ynode *n = bc_ytree_get(map, key);

	*out = n;
	return n ? bc_ld_want_type(n, BC_Y_MAP, key, e) : 0;
}

/* ---- sections ---- */

/* A per-axle pair: one value for both, or {front, rear}. */
int bc_ld_get_pair(const struct bc_ynode *root, const char *key, struct bc_dim dim, enum range r,
		   double out[BC_MAX_AXLES], bool *present, struct bc_err *e)
{
	static const char *const keys[] = { "front", "rear" };
	const struct bc_ynode *n = bc_ytree_get(root, key);

	*present = n != NULL;
	if (!n)
		return 0;
	if (n->type == BC_Y_MAP)
		return bc_ld_check_keys(n, key, keys, 2, e) ||
		       bc_ld_get_qty(n, key, "front", dim, 0, r, true, 0, &out[BC_FRONT], e) ||
		       bc_ld_get_qty(n, key, "rear", dim, 0, r, true, 0, &out[BC_REAR], e);
	if (bc_ld_node_qty(n, dim, 0, &out[BC_FRONT], e) || bc_ld_check_range(n, out[BC_FRONT], r, e))
		return -1;
	out[BC_REAR] = out[BC_FRONT];
	return 0;
}

int bc_ld_get_name(const struct bc_ynode *c, const char *list, const char *what, const struct bc_ynode **out,
		   struct bc_err *e)
{
	const struct bc_ynode *nm = bc_ytree_get(c, "name");

	if (!nm || bc_ld_scalar_of(nm, e)) {
		if (!nm)
			bc_err_at(e, &c->pos, "%s: missing key 'name'", list);
		return -1;
	}
	if (!nm->value[0] || strlen(nm->value) > 40 || strchr(nm->value, '.')) {
		bc_err_at(e, &nm->pos, "name: %s name of 1 to 40 characters without '.' (got '%.40s')", what, nm->value);
		return -1;
	}
	*out = nm;
	return 0;
}
