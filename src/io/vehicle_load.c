/* Schema 1 vehicle files: every key, its dimension, default and range. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "units.h"
#include "vehicle_load_int.h"

static int load_tree(struct bc_vehicle_doc *d, struct bc_err *e)
{
	static const char *const keys[] = { "brakecalc", "name", "wheelbase", "tire_radius", "loads",
					    "brakes", "proportioning", "hydraulics", "aero",
					    "rolling_resistance", "friction", "driveline", "rotating_mass_factor", "response",
					    "requirements", "wet_road_valve", "retarder", "review",
					    "tolerances", "wheel_inertia", "tyres", "tyre", "ebd", "abs",
					    "lockup_risk", "air_system", "axles", "groups", "units",
					    "ambient_temperature", "category", "max_speed", "source" };
	const struct bc_ynode *root = d->tree, *ver, *nm, *p;
	struct bc_vehicle *v = &d->v;

	if (bc_ld_want_type(root, BC_Y_MAP, "vehicle file", e) || bc_ld_check_keys(root, "the vehicle file", keys, NKEYS(keys), e))
		return -1;
	ver = bc_ytree_get(root, "brakecalc");
	if (!ver) {
		bc_err_at(e, &root->pos, "missing key 'brakecalc' (the schema version: brakecalc: 1)");
		return -1;
	}
	if (bc_ld_scalar_of(ver, e))
		return -1;
	if (strcmp(ver->value, "1") != 0) {
		bc_err_at(e, &ver->pos, "unsupported schema version '%.20s' (this brakecalc reads 1)", ver->value);
		return -1;
	}
	nm = bc_ytree_get(root, "name");
	if (nm && bc_ld_scalar_of(nm, e))
		return -1;
	v->name = nm ? nm->value : "";
	v->valve.present = false;
	v->axle[BC_FRONT].name = "front";
	v->axle[BC_REAR].name = "rear";
	if (bc_ytree_get(root, "units")) {
		/* the units form (SPEC 4.15): a combination */
		if (bc_ld_load_units(root, d, e) || bc_ld_load_loads(root, d, e) ||
		    bc_ld_get_map(root, "proportioning", &p, e) || (p && bc_ld_load_valve(p, d, e)))
			return -1;
	} else if (bc_ytree_get(root, "axles") || bc_ytree_get(root, "groups")) {
		/* the axles form (SPEC 4.14): positions, then the loads on them */
		if (!bc_ytree_get(root, "axles")) {
			bc_err_at(e, &bc_ytree_get(root, "groups")->key_pos, "groups: give the axles they group ('axles')");
			return -1;
		}
		if (bc_ld_load_axle_list(root, d, e) || bc_ld_load_loads(root, d, e) || bc_ld_get_map(root, "proportioning", &p, e) ||
		    (p && bc_ld_load_valve(p, d, e)))
			return -1;
	} else if (bc_ld_get_qty(root, "the vehicle file", "wheelbase", BC_DIM_LENGTH, 0, R_POS, true, 0, &v->wheelbase_m, e) ||
		   (bc_two_axle_layout(v), bc_ld_load_tire(root, d, e)) || bc_ld_load_loads(root, d, e) ||
		   bc_ld_load_brakes(root, d, e)) {
		return -1;
	}
	if (bc_ld_load_hydraulics(root, d, e) || bc_ld_load_aero(root, d, e) ||
	    bc_ld_load_rolling(root, d, e) || bc_ld_load_friction(root, d, e) || bc_ld_load_driveline(root, d, e) ||
	    bc_ld_get_qty(root, "the vehicle file", "rotating_mass_factor", BC_DIM_NONE, 0, R_GE1, false, 1,
		    &v->rotating_mass_factor, e) ||
	    bc_ld_load_response(root, d, e) || bc_ld_load_requirements(root, d, e) || bc_ld_load_retarder(root, d, e) ||
	    bc_ld_load_review(root, d, e) || bc_ld_load_sim(root, d, e) || bc_ld_load_lockup_risk(root, d, e) ||
	    (d->axles_form && bc_ld_load_axle_extras(root, d, e)) ||
	    bc_ld_load_air(root, d, e) || bc_ld_check_chambers(root, d, e) || bc_ld_load_thermal(root, d, e) ||
	    bc_ld_load_source(root, d, e))
		return -1;
	if (v->friction.has_load && bc_ld_check_peak_load(root, d, e))
		return -1;
	/* the knee in force: the default load's (the command line selects another) */
	if (v->valve.present && v->nloads > 0)
		v->valve.knee_pa = bc_valve_knee_at(v, &v->loads[0]);
	if (bc_ytree_get(root, "wet_road_valve")) {
		v->has_wet_road_valve = true;
		if (bc_ld_get_qty(root, "the vehicle file", "wet_road_valve", BC_DIM_NONE, 0, R_POS, true, 0,
			    &v->wet_road_valve, e))
			return -1;
		if (!(v->wet_road_valve <= 1)) {
			const struct bc_ynode *n = bc_ytree_get(root, "wet_road_valve");

			bc_err_at(e, &n->pos, "wet_road_valve must lie in (0, 1] (got '%s')", n->value);
			return -1;
		}
	}
	return 0;
}

int bc_requirements_load_file(const char *path, struct bc_vehicle_doc *d, struct bc_err *e)
{
	static const char *const keys[] = { "requirements" };
	struct bc_pos pos = { path, 0, 0 };
	struct bc_ynode *tree;
	FILE *f = fopen(path, "rb");
	char *buf;
	size_t len;
	int rc = -1;

	if (!f) {
		bc_err_at(e, &pos, "cannot open: %s", strerror(errno));
		return -1;
	}
	buf = malloc(BC_MAX_REQ_FILE + 1);
	if (!buf) {
		fclose(f);
		bc_err_at(e, &pos, "out of memory");
		return -1;
	}
	len = fread(buf, 1, BC_MAX_REQ_FILE + 1, f);
	fclose(f);
	if (len > BC_MAX_REQ_FILE) {
		bc_err_at(e, &pos, "file too large for a requirement list");
		free(buf);
		return -1;
	}
	tree = bc_ytree_parse(buf, len, path, e);
	free(buf);
	if (!tree)
		return -1;
	if (tree->type == BC_Y_MAP && (bc_ld_check_keys(tree, "the requirement file", keys, 1, e) ||
				       !bc_ytree_get(tree, "requirements"))) {
		if (!bc_ytree_get(tree, "requirements"))
			bc_err_at(e, &tree->pos, "missing key 'requirements'");
		goto out;
	}
	if (tree->type == BC_Y_SCALAR) {
		bc_err_at(e, &tree->pos, "requirement file: expected a list or a map, got a scalar");
		goto out;
	}
	free(d->reqs);
	d->reqs = NULL;
	d->v.reqs = NULL;
	d->v.nreqs = 0;
	if (bc_ld_load_requirements(tree, d, e))
		goto out;
	/* the names point into the tree: keep it with the vehicle */
	d->extra_tree = tree;
	tree = NULL;
	rc = 0;
out:
	bc_ytree_free(tree);
	return rc;
}

long bc_vehicle_find_load(const struct bc_vehicle *v, const char *name)
{
	size_t i;

	for (i = 0; i < v->nloads; i++)
		if (strcmp(v->loads[i].name, name) == 0)
			return (long)i;
	return -1;
}

void bc_vehicle_doc_release(struct bc_vehicle_doc *d)
{
	free(d->loads);
	free(d->reqs);
	bc_ytree_free(d->tree);
	bc_ytree_free(d->extra_tree);
	free(d->origin);
	free(d->header_comment);
	memset(d, 0, sizeof *d);
}

/* The file's leading comment block (SPEC 4.18): its '#' lines before the
 * first other line, each without '#' and one following space, joined by
 * newlines; NULL without one. -1 when out of memory. */
static int header_comment(const char *buf, size_t len, char **out)
{
	size_t i = 0, n = 0;
	char *s;

	*out = NULL;
	s = malloc(len + 1);
	if (!s)
		return -1;
	while (i < len && buf[i] == '#') {
		size_t j = i + 1;

		if (j < len && buf[j] == ' ')
			j++;
		if (n)
			s[n++] = '\n';
		while (j < len && buf[j] != '\n' && buf[j] != '\r')
			s[n++] = buf[j++];
		while (j < len && (buf[j] == '\r' || buf[j] == '\n'))
			if (buf[j++] == '\n')
				break;
		i = j;
	}
	if (!n && !(i > 0)) {
		free(s);
		return 0;
	}
	s[n] = '\0';
	*out = s;
	return 0;
}

int bc_vehicle_load_buffer(const char *buf, size_t len, const char *origin,
			   const char *const *sets, size_t nsets, struct bc_vehicle_doc *d,
			   struct bc_err *e)
{
	size_t i;

	memset(d, 0, sizeof *d);
	d->origin = malloc(strlen(origin) + 1);
	if (!d->origin) {
		bc_err_set(e, "out of memory");
		return -1;
	}
	memcpy(d->origin, origin, strlen(origin) + 1);
	d->tree = bc_ytree_parse(buf, len, d->origin, e);
	if (!d->tree)
		goto fail;
	for (i = 0; i < nsets; i++) {
		if (d->tree->type != BC_Y_MAP) {
			bc_err_at(e, &d->tree->pos, "vehicle file: expected a map, got %s",
				  bc_ytree_type_name(d->tree->type));
			goto fail;
		}
		if (bc_ytree_set(d->tree, sets[i], e))
			goto fail;
	}
	if (load_tree(d, e) || bc_tolerances_load(d, e))
		goto fail;
	if (header_comment(buf, len, &d->header_comment)) {
		bc_err_set(e, "out of memory");
		goto fail;
	}
	return 0;
fail:
	bc_vehicle_doc_release(d);
	return -1;
}

int bc_vehicle_load_file(const char *path, const char *const *sets, size_t nsets,
			 struct bc_vehicle_doc *d, struct bc_err *e)
{
	struct bc_pos pos = { path, 0, 0 };
	struct stat sb;
	FILE *f;
	char *buf = NULL;
	size_t len = 0, cap = 0, n;
	int rc = -1;

	memset(d, 0, sizeof *d);
	f = fopen(path, "rb");
	if (!f) {
		bc_err_at(e, &pos, "cannot open: %s", strerror(errno));
		return -1;
	}
	if (fstat(fileno(f), &sb) == 0 && S_ISDIR(sb.st_mode)) {
		bc_err_at(e, &pos, "is a directory, not a vehicle file");
		goto out;
	}
	for (;;) {
		if (len == cap) {
			char *nb;

			if (cap >= BC_Y_MAX_INPUT) {
				bc_err_at(e, &pos, "file too large (over %u MiB)", BC_Y_MAX_INPUT >> 20);
				goto out;
			}
			cap = cap ? cap * 2 : 65536;
			nb = realloc(buf, cap);
			if (!nb) {
				bc_err_at(e, &pos, "out of memory");
				goto out;
			}
			buf = nb;
		}
		n = fread(buf + len, 1, cap - len, f);
		len += n;
		if (n == 0)
			break;
	}
	if (ferror(f)) {
		bc_err_at(e, &pos, "read error: %s", strerror(errno));
		goto out;
	}
	rc = bc_vehicle_load_buffer(buf, len, path, sets, nsets, d, e);
out:
	free(buf);
	fclose(f);
	return rc;
}
