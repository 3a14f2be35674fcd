/* What every subcommand adds to its output for a combination (SPEC 4.15):
 * the couplings' forces, each unit's totals, the lock order. */
#include <stdio.h>
#include <string.h>

#include "cli.h"

static const char *const coupling_type[] = { "none", "fifth-wheel", "drawbar", "hitch" };

/* prefix + name, a label or key built at run time, kept by the document */
static const char *kept(struct bc_doc *d, const char *prefix, const char *name)
{
	char buf[96];

	snprintf(buf, sizeof buf, "%s%s", prefix, name);
	return bc_doc_keep(d, buf);
}

void bc_cli_couplings_of(struct bc_cli *c, struct bc_onode *row, const double *h_n, const double *v_n, bool columns)
{
	const struct bc_vehicle *v = &c->vdoc.v;
	struct bc_doc *d = &c->doc;
	struct bc_onode *arr;
	int i;

	if (!bc_is_combination(v))
		return;
	if (columns && !bc_cli_axle_groups(c)) {
		/* tables: one H and V column per coupling, named by the towing
		 * unit (CSV: the couplings' column groups, SPEC 4.18) */
		for (i = 0; i + 1 < v->nunits; i++) {
			const char *k = kept(d, "H_", v->unit[i].name);

			bc_out_num(d, row, k, k, BC_Q_FORCE, 1, h_n[i]);
			k = kept(d, "V_", v->unit[i].name);
			bc_out_num(d, row, k, k, BC_Q_FORCE, 1, v_n[i]);
		}
		return;
	}
	arr = bc_out_arr(d, row, "couplings", "Couplings");
	for (i = 0; i + 1 < v->nunits; i++) {
		struct bc_onode *r = bc_out_row(d, arr);

		bc_out_str(d, r, "unit", "towing unit", v->unit[i].name);
		bc_out_str(d, r, "type", "type", coupling_type[v->unit[i].coupling]);
		bc_out_num(d, r, "horizontal_force", "H", BC_Q_FORCE, 1, h_n[i]);
		bc_out_num(d, r, "vertical_load", "V", BC_Q_FORCE, 1, v_n[i]);
	}
}

void bc_cli_couplings(struct bc_cli *c, struct bc_onode *row, const double *force_n, double z, bool columns)
{
	const struct bc_vehicle *v = &c->vdoc.v;
	struct bc_doc *d = &c->doc;
	double axle_n[BC_MAX_AXLES], us[2 * BC_MAX_UNITS];
	struct bc_couplings cpl;
	struct bc_onode *arr;
	int i, j;

	if (!bc_is_combination(v))
		return;
	bc_combination_loads(v, c->load, force_n, z, axle_n, us, &cpl);
	bc_cli_couplings_of(c, row, cpl.h_n, cpl.v_n, columns);
	if (!bc_cli_axle_groups(c))
		return;
	/* each unit's brake force, ground load and braking coefficient */
	arr = bc_out_arr(d, row, "units", "Units");
	for (i = 0; i < v->nunits; i++) {
		const struct bc_unit *u = &v->unit[i];
		struct bc_onode *r = bc_out_row(d, arr);
		double f = 0, n = 0;

		for (j = u->first; j < u->first + u->naxles; j++) {
			f += force_n[j];
			n += axle_n[j];
		}
		bc_out_str(d, r, "name", "unit", u->name);
		bc_out_num(d, r, "force", "force", BC_Q_FORCE, 1, f);
		bc_out_num(d, r, "ground_load", "ground load", BC_Q_FORCE, 1, n);
		bc_out_num(d, r, "braking_coefficient", "f", BC_Q_NONE, 4, n > 0 ? f / n : BC_NAN);
	}
}

void bc_cli_lock_order(struct bc_cli *c, struct bc_onode *row, const double *lock_pressure_pa)
{
	const struct bc_vehicle *v = &c->vdoc.v;
	struct bc_doc *d = &c->doc;
	int order[BC_MAX_AXLES], n = 0, i, j;

	if (!bc_is_combination(v))
		return;
	for (i = 0; i < v->naxles; i++) {
		if (isnan(lock_pressure_pa[i]))
			continue;
		/* by lock pressure; on a tie the axle ahead */
		for (j = n; j > 0 && lock_pressure_pa[order[j - 1]] > lock_pressure_pa[i]; j--)
			order[j] = order[j - 1];
		order[j] = i;
		n++;
	}
	if (bc_cli_axle_groups(c)) {
		/* JSON, and CSV's one field of names joined by ';' (SPEC 4.18) */
		struct bc_onode *arr = bc_out_arr(d, row, "lock_order", "Lock order");

		for (i = 0; i < n; i++) {
			struct bc_onode *r = bc_out_row(d, arr);
			const struct bc_axle *a = &v->axle[order[i]];

			bc_out_str(d, r, "name", "axle", a->name);
			bc_out_str(d, r, "unit", "unit", v->unit[a->unit].name);
			bc_out_str(d, r, "consequence", "consequence",
				   bc_lock_consequence_str(bc_lock_consequence(v, order[i])));
		}
	} else {
		char buf[BC_MAX_AXLES * 42] = "";
		size_t used = 0;

		for (i = 0; i < n; i++) {
			int w = snprintf(buf + used, sizeof buf - used, "%s%s", i ? ";" : "", v->axle[order[i]].name);

			if (w < 0 || (size_t)w >= sizeof buf - used)
				break;
			used += (size_t)w;
		}
		bc_out_str(d, row, "lock_order", "lock order", buf);
	}
}

int bc_cli_no_combination(struct bc_cli *c, const char *what)
{
	if (!bc_is_combination(&c->vdoc.v))
		return 0;
	bc_err_set(&c->e, "%s: not for combination vehicles (SPEC 4.15 gives show, stop, ideal, efficiency, check, "
		   "diagram --kind coefficient|efficiency, air and retarder); '%s' has %d units", what,
		   c->vdoc.v.name, c->vdoc.v.nunits);
	return -1;
}
