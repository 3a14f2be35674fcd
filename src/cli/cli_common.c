#include <errno.h>
#include <fcntl.h>
#include <getopt.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli.h"

enum { G_FORMAT = 1000, G_UNITS, G_LOAD, G_SET, G_HELP, G_VERSION, G_OUTPUT, G_TABLE };

static const struct bc_optdef global_opts[] = {
	{ "format", 1, G_FORMAT }, { "units", 1, G_UNITS }, { "load", 1, G_LOAD },
	{ "set", 1, G_SET },       { "help", 0, G_HELP },   { "version", 0, G_VERSION },
	{ "output", 1, G_OUTPUT }, { "table", 1, G_TABLE },
};

const struct bc_optset bc_global_optset = BC_OPTSET(global_opts);

#define NGLOBAL (sizeof global_opts / sizeof global_opts[0])
#define MAX_OPTS 64

static const char *opt_name(const struct option *lo, int val)
{
	for (; lo->name; lo++)
		if (lo->val == val)
			return lo->name;
	return "?";
}

static int global_opt(struct bc_cli *c, int id, const char *arg)
{
	struct bc_pos op = { NULL, 0, 0 };

	switch (id) {
	case G_OUTPUT:
		if (!arg[0]) {
			bc_err_set(&c->e, "-o: give a file name (or - for stdout)");
			return -1;
		}
		c->output = arg;
		return 0;
	case G_TABLE:
		if (!arg[0] || strlen(arg) >= BC_TABLE_NAME_MAX) {
			bc_err_set(&c->e, "--table: give a table's dotted key path (or summary)");
			return -1;
		}
		c->table = arg;
		return 0;
	case G_FORMAT:
		c->fmt_given = true;
		op.origin = "--format";
		if (strcmp(arg, "auto") == 0)
			c->fmt_given = false; /* as if not given: resolved after parsing */
		else if (strcmp(arg, "table") == 0)
			c->fmt = BC_FMT_TABLE;
		else if (strcmp(arg, "csv") == 0)
			c->fmt = BC_FMT_CSV;
		else if (strcmp(arg, "json") == 0)
			c->fmt = BC_FMT_JSON;
		else if (strcmp(arg, "html") == 0)
			c->fmt = BC_FMT_HTML;
		else {
			bc_err_at(&c->e, &op, "expected auto, table, csv or json (report: html or json), got '%.40s'", arg);
			return -1;
		}
		return 0;
	case G_UNITS:
		op.origin = "--units";
		if (strcmp(arg, "si") == 0)
			c->units = BC_UNITS_SI;
		else if (strcmp(arg, "us") == 0)
			c->units = BC_UNITS_US;
		else {
			bc_err_at(&c->e, &op, "expected si or us, got '%.40s'", arg);
			return -1;
		}
		return 0;
	case G_LOAD:
		c->load_name = arg;
		return 0;
	case G_SET:
		if (c->nsets >= BC_MAX_SETS) {
			bc_err_set(&c->e, "--set: at most %d overrides", BC_MAX_SETS);
			return -1;
		}
		c->sets[c->nsets++] = arg;
		return 0;
	default:
		return 0;
	}
}

static int once(struct bc_cli *c, unsigned *seen, int id, const char *opt)
{
	unsigned bit = 1u << (id & 31);

	if (*seen & bit) {
		bc_err_set(&c->e, "%s: given twice", opt);
		return -1;
	}
	*seen |= bit;
	return 0;
}

static int select_load(struct bc_cli *c)
{
	const struct bc_vehicle *v = &c->vdoc.v;
	long idx = 0;

	if (c->load_name) {
		const char *names[BC_MAX_LOADS];
		const char *hint;
		size_t i;

		idx = bc_vehicle_find_load(v, c->load_name);
		if (idx < 0) {
			for (i = 0; i < v->nloads; i++)
				names[i] = v->loads[i].name;
			hint = bc_did_you_mean(c->load_name, names, v->nloads);
			if (hint)
				bc_err_set(&c->e, "--load: no load condition '%.60s' in %s (did you mean '%s'?)",
					   c->load_name, c->vehicle_path, hint);
			else
				bc_err_set(&c->e, "--load: no load condition '%.60s' in %s", c->load_name,
					   c->vehicle_path);
			return -1;
		}
	}
	c->load_idx = (size_t)idx;
	c->load = &v->loads[idx];
	bc_cli_valve_at_load(c);
	return 0;
}

void bc_cli_valve_at_load(struct bc_cli *c)
{
	struct bc_vehicle *v = &c->vdoc.v;

	/* a sensing valve's knee in force follows the selected load (SPEC 4.13) */
	if (v->valve.present && c->load)
		v->valve.knee_pa = bc_valve_knee_at(v, c->load);
}

/* -o FILE's format from its extension unless -f is given (SPEC 4.18): .csv,
 * .json, .txt or .table, .svg (diagram only); anything else a usage error. */
static int output_format(struct bc_cli *c)
{
	static const struct {
		const char *ext;
		int fmt; /* -1: SVG */
	} exts[] = { { ".csv", BC_FMT_CSV }, { ".json", BC_FMT_JSON }, { ".txt", BC_FMT_TABLE },
		     { ".table", BC_FMT_TABLE }, { ".svg", -1 }, { ".html", BC_FMT_HTML } };
	const char *dot;
	bool svg_cmd = c->cmd_name && strcmp(c->cmd_name, "diagram") == 0;
	bool report = c->cmd_name && strcmp(c->cmd_name, "report") == 0;
	struct stat sb;
	size_t i;

	if (!c->output || strcmp(c->output, "-") == 0)
		return 0;
	if (stat(c->output, &sb) == 0 && S_ISDIR(sb.st_mode)) {
		bc_err_set(&c->e, "-o %.200s: is a folder", c->output);
		return -1;
	}
	if ((svg_cmd || (report && !c->fmt_given)) && lstat(c->output, &sb) == 0 && !S_ISREG(sb.st_mode))
		return 0; /* a device, a pipe or a link (/dev/stdout) takes the SVG (the HTML) as it is */
	dot = strrchr(c->output, '.');
	if (dot && strchr(dot, '/'))
		dot = NULL; /* a dot in a folder's name */
	for (i = 0; dot && i < sizeof exts / sizeof exts[0]; i++)
		if (strcasecmp(dot, exts[i].ext) == 0)
			break;
	if (svg_cmd) {
		if (!dot || i == sizeof exts / sizeof exts[0] || exts[i].fmt != -1) {
			bc_err_set(&c->e, "-o %.200s: diagram writes SVG: give a .svg file (or - for stdout)", c->output);
			return -1;
		}
		return 0;
	}
	if (report) {
		if (c->fmt_given)
			return 0;
		if (!dot || i == sizeof exts / sizeof exts[0] || (exts[i].fmt != BC_FMT_HTML && exts[i].fmt != BC_FMT_JSON)) {
			bc_err_set(&c->e, "-o %.200s: report writes HTML or JSON: give a .html or .json file (or - for stdout)",
				   c->output);
			return -1;
		}
		c->fmt = (enum bc_format)exts[i].fmt;
		c->output_ext_fmt = true;
		return 0;
	}
	if (dot && i < sizeof exts / sizeof exts[0] && (exts[i].fmt == -1 || exts[i].fmt == BC_FMT_HTML)) {
		bc_err_set(&c->e, "-o %.200s: only %s writes %s; %s writes .csv, .json, .txt or .table", c->output,
			   exts[i].fmt == -1 ? "diagram" : "report", exts[i].fmt == -1 ? "SVG" : "HTML",
			   c->cmd_name ? c->cmd_name : "this subcommand");
		return -1;
	}
	if (c->fmt_given)
		return 0;
	if (!dot || i == sizeof exts / sizeof exts[0]) {
		bc_err_set(&c->e, "-o %.200s: name the format by the extension .csv, .json, .txt or .table (any case), "
			   "or give -f", c->output);
		return -1;
	}
	c->fmt = (enum bc_format)exts[i].fmt;
	c->output_ext_fmt = true;
	return 0;
}

int bc_cli_write_file(struct bc_cli *c, const char *path, const char *buf, size_t len)
{
	char tmp[4096];
	struct stat sb;
	mode_t um;
	FILE *f;
	int fd;

	if (!path || strcmp(path, "-") == 0)
		return fwrite(buf, 1, len, c->out) == len ? 0 : -1;
	/* a device, a pipe or a symbolic link (/dev/stdout, a FIFO) is written
	 * where it points, never replaced */
	if (lstat(path, &sb) == 0 && (S_ISLNK(sb.st_mode) || !S_ISREG(sb.st_mode))) {
		if (stat(path, &sb) != 0)
			sb.st_mode = 0;
		if (S_ISDIR(sb.st_mode) || !(f = fopen(path, "w"))) {
			bc_err_set(&c->e, "-o %.200s: %s", path, S_ISDIR(sb.st_mode) ? "is a folder" : strerror(errno));
			return -1;
		}
		if (fwrite(buf, 1, len, f) != len || fclose(f) != 0) {
			bc_err_set(&c->e, "-o %.200s: writing failed", path);
			return -1;
		}
		return 0;
	}
	if (snprintf(tmp, sizeof tmp, "%s.tmpXXXXXX", path) >= (int)sizeof tmp) {
		bc_err_set(&c->e, "-o: file name too long");
		return -1;
	}
	fd = mkstemp(tmp);
	if (fd < 0 || !(f = fdopen(fd, "w"))) {
		bc_err_set(&c->e, "-o %.200s: %s", path, strerror(errno));
		if (fd >= 0) {
			close(fd);
			unlink(tmp);
		}
		return -1;
	}
	/* the mode a plain create gives: 0666 less the umask (mkstemp's is 0600) */
	um = umask(0);
	umask(um);
	if (fchmod(fd, 0666 & ~um) != 0 || fwrite(buf, 1, len, f) != len || fflush(f) != 0 || ferror(f)) {
		bc_err_set(&c->e, "-o %.200s: writing failed: %s", path, strerror(errno));
		fclose(f);
		unlink(tmp);
		return -1;
	}
	if (fclose(f) != 0) {
		bc_err_set(&c->e, "-o %.200s: writing failed: %s", path, strerror(errno));
		unlink(tmp);
		return -1;
	}
	if (rename(tmp, path) != 0) {
		bc_err_set(&c->e, "-o %.200s: %s", path, strerror(errno));
		unlink(tmp);
		return -1;
	}
	return 0;
}

int bc_cli_parse(struct bc_cli *c, int argc, char **argv, const struct bc_optdef *defs, size_t ndefs,
		 bc_opt_fn on_opt, void *state, unsigned *seen)
{
	struct option lo[MAX_OPTS + 1];
	size_t n = 0, i;
	int ch;
	char opt[48];

	for (i = 0; i < NGLOBAL; i++, n++) {
		lo[n].name = global_opts[i].name;
		lo[n].has_arg = global_opts[i].has_arg;
		lo[n].flag = NULL;
		lo[n].val = global_opts[i].id;
	}
	for (i = 0; i < ndefs && n < MAX_OPTS; i++, n++) {
		lo[n].name = defs[i].name;
		lo[n].has_arg = defs[i].has_arg;
		lo[n].flag = NULL;
		lo[n].val = defs[i].id;
	}
	memset(&lo[n], 0, sizeof lo[n]);
	optind = 0; /* glibc: full reset, so bc_main can run more than once */
	opterr = 0;
	while ((ch = getopt_long(argc, argv, ":f:u:ho:j:", lo, NULL)) != -1) {
		switch (ch) {
		case 'f': ch = G_FORMAT; break;
		case 'u': ch = G_UNITS; break;
		case 'h': ch = G_HELP; break;
		case 'o': ch = G_OUTPUT; break;
		case 'j': {
			/* -j is short for a command's --jobs */
			const char *longname = "jobs";

			for (i = 0; i < ndefs && strcmp(defs[i].name, longname) != 0; i++)
				;
			if (i == ndefs) {
				bc_err_set(&c->e, "unknown option '-%c' (see --help)", ch);
				return -1;
			}
			ch = defs[i].id;
			break;
		}
		default: break;
		}
		if (ch == ':') {
			if (optopt == 'f' || optopt == 'u' || optopt == 'o' || optopt == 'j')
				bc_err_set(&c->e, "option '-%c' needs a value", optopt);
			else
				bc_err_set(&c->e, "option '--%s' needs a value", opt_name(lo, optopt));
			return -1;
		}
		if (ch == '?') {
			if (optopt && optopt < 256)
				bc_err_set(&c->e, "unknown option '-%c' (see --help)", optopt);
			else
				bc_err_set(&c->e, "unknown option '%.60s' (see --help)", argv[optind - 1]);
			return -1;
		}
		snprintf(opt, sizeof opt, "--%s", opt_name(lo, ch));
		if (ch >= G_FORMAT && ch <= G_TABLE) {
			if ((ch != G_SET && once(c, &c->seen_global, ch - G_FORMAT, opt)) || global_opt(c, ch, optarg))
				return -1;
		} else if ((!(ch & BC_OPT_MULTI) && once(c, seen, ch, opt)) || on_opt(c, state, ch, opt, optarg)) {
			return -1;
		}
	}
	if (output_format(c))
		return -1;
	if (c->table && c->cmd_name && (strcmp(c->cmd_name, "report") == 0 || strcmp(c->cmd_name, "diagram") == 0)) {
		bc_err_set(&c->e, "--table: %s writes no table (it picks a table of CSV or -f table)", c->cmd_name);
		return -1;
	}
	if (c->cmd_name && strcmp(c->cmd_name, "report") == 0) {
		/* the report writes HTML wherever stdout goes, or its JSON tree */
		if (!c->fmt_given && !c->output_ext_fmt)
			c->fmt = BC_FMT_HTML;
		if (c->fmt != BC_FMT_HTML && c->fmt != BC_FMT_JSON) {
			bc_err_set(&c->e, "--format: report writes html or json");
			return -1;
		}
	} else if (c->fmt == BC_FMT_HTML) {
		bc_err_set(&c->e, "--format html: only report writes HTML (%s writes %s)", c->cmd_name ? c->cmd_name : "this subcommand",
			   c->cmd_name && strcmp(c->cmd_name, "diagram") == 0 ? "SVG" : "table, csv or json");
		return -1;
	} else if (!c->fmt_given && !c->output_ext_fmt) {
		c->fmt = isatty(fileno(c->out)) ? BC_FMT_TABLE : BC_FMT_CSV; /* -f auto (SPEC 4.18) */
	}
	if (optind >= argc && c->vehicle_optional)
		return 0;
	if (optind >= argc) {
		bc_err_set(&c->e, "missing VEHICLE.yaml (see --help)");
		return -1;
	}
	if (optind + 1 < argc) {
		bc_err_set(&c->e, "unexpected argument '%.60s' (one VEHICLE.yaml only)", argv[optind + 1]);
		return -1;
	}
	c->vehicle_path = argv[optind];
	if (bc_vehicle_load_file(c->vehicle_path, c->sets, c->nsets, &c->vdoc, &c->e))
		return -1;
	c->have_vehicle = true;
	c->doc.axle_groups = c->vdoc.axles_form || c->vdoc.units_form;
	return select_load(c);
}

int bc_cli_qty(struct bc_cli *c, const char *opt, const char *arg, struct bc_dim dim, unsigned flags,
	       double *out)
{
	char why[256];

	if (bc_quantity_parse(arg, dim, flags, out, why, sizeof why)) {
		bc_err_set(&c->e, "%s: %s", opt, why);
		return -1;
	}
	return 0;
}

int bc_cli_num(struct bc_cli *c, const char *opt, const char *arg, double lo, double hi, double *out)
{
	if (bc_cli_qty(c, opt, arg, BC_DIM_NONE, 0, out))
		return -1;
	if (!(*out >= lo && *out <= hi)) {
		bc_err_set(&c->e, "%s must lie in [%g, %g] (got '%.40s')", opt, lo, hi, arg);
		return -1;
	}
	return 0;
}

int bc_cli_needs(struct bc_cli *c, const char *cmd, const char *key)
{
	bc_err_set(&c->e, "%s: %s needs '%s' in the vehicle file (or --set %s=...)", c->vehicle_path, cmd,
		   key, key);
	return BC_EXIT_USAGE;
}

long bc_cli_steps(struct bc_cli *c, double step, double max, const char *what)
{
	double n;

	if (!(step > 0) || !(max > 0)) {
		bc_err_set(&c->e, "%s: step and maximum must be > 0", what);
		return -1;
	}
	n = floor(max / step * (1 + 1e-9) + 1e-9);
	if (!(n <= 100000)) {
		bc_err_set(&c->e, "%s: more than 100000 rows; use a larger step", what);
		return -1;
	}
	return (long)n;
}

int bc_cli_wet_road(struct bc_cli *c, const char *cmd)
{
	if (!c->vdoc.v.has_wet_road_valve)
		return bc_cli_needs(c, cmd, "wet_road_valve"), -1;
	c->vdoc.v.wet_road_engaged = true;
	bc_cli_valve_at_load(c); /* an inertia valve's knee moves with the front pressure */
	return 0;
}

/* The decimal a double prints as (shortest round trip), SI factor 1. */
static void dec_of(double x, struct bc_qdec *dec)
{
	char b[48], why[64];
	double y;

	bc_fmt_double(b, sizeof b, x);
	if (bc_quantity_parse_dec(b, BC_DIM_NONE, 0, &y, dec, why, sizeof why) != 0) {
		memset(dec, 0, sizeof *dec);
		dec->m = 1;
		dec->factor = x;
		dec->p10 = BC_QDEC_NOT_P10;
	}
}

double bc_cli_step_value(long i, double step)
{
	/* the step's decimal times i, rounded once: 3 x 0.1 is 0.3, not
	 * 0.30000000000000004 (SPEC 4.18) */
	return bc_decimal_multiple(step, i);
}

int bc_cli_qty_dec(struct bc_cli *c, const char *opt, const char *arg, struct bc_dim dim, unsigned flags,
		   double *out, struct bc_qdec *dec)
{
	char why[256];

	if (bc_quantity_parse_dec(arg, dim, flags, out, dec, why, sizeof why)) {
		bc_err_set(&c->e, "%s: %s", opt, why);
		return -1;
	}
	if (!dec->exact) /* more than 18 digits: the double it reads as */
		dec_of(*out, dec);
	return 0;
}

long bc_cli_grid(struct bc_cli *c, enum bc_qty q, double r_si, double cap_si, bool step_given, bool end_given,
		 double end_si, struct bc_qdec *step, const char *what)
{
	double per, r, t, sv, n;
	static const int mult[] = { 10, 20, 25, 50 };
	int k, i;

	bc_qty_unit(q, c->units, &per);
	if (!step_given) {
		/* the smallest {1, 2, 2.5, 5} 10^k at least R/20, in the display unit */
		r = (end_given ? end_si : r_si) / per;
		if (!(r > 0) || !isfinite(r)) {
			bc_err_set(&c->e, "%s: the range is empty", what);
			return -1;
		}
		t = r / 20;
		k = (int)floor(log10(t));
		for (;; k++) {
			for (i = 0; i < 4; i++) {
				double x = mult[i] * pow(10, k - 1);

				if (x >= t * (1 - 1e-12))
					break;
			}
			if (i < 4)
				break;
		}
		memset(step, 0, sizeof *step);
		step->m = mult[i];
		step->e = k - 1;
		step->factor = per;
		step->p10 = bc_quantity_pow10(per);
		step->exact = true;
	}
	c->doc.grid_unit_si = step->factor;
	sv = bc_qdec_value(step, 1, true);
	if (!(sv > 0) || !isfinite(sv)) {
		bc_err_set(&c->e, "%s: the step must be > 0", what);
		return -1;
	}
	if (end_given)
		return bc_cli_steps(c, sv, end_si, what);
	/* the smallest whole number of steps at or beyond R, none beyond a cap */
	n = ceil(r_si / sv * (1 - 1e-9));
	if (isfinite(cap_si) && n * sv > cap_si * (1 + 1e-9))
		n = floor(cap_si / sv * (1 + 1e-9));
	if (!(n <= 100000)) {
		bc_err_set(&c->e, "%s: more than 100000 rows; use a larger step", what);
		return -1;
	}
	return n < 0 ? 0 : (long)n;
}

int bc_cli_pressure_limit(struct bc_cli *c, const char *cmd, double pedal_n, double *p_max, enum bc_limited_by *by)
{
	const struct bc_vehicle *v = &c->vdoc.v;

	if (pedal_n > 0 && !v->hyd.present)
		return bc_cli_needs(c, cmd, "hydraulics"), -1;
	if (pedal_n > 0 && v->hyd.booster.present && isnan(v->hyd.booster.ratio))
		return bc_cli_needs(c, cmd, "hydraulics.booster.ratio"), -1;
	if (bc_pressure_limit(v, pedal_n, false, p_max, by) != BC_OK) {
		bc_err_set(&c->e, "%s: no pressure limit from a pedal force of %g N", cmd, pedal_n);
		return -1;
	}
	return 0;
}

const char *bc_cli_limit_source(enum bc_limited_by by)
{
	switch (by) {
	case BC_LIM_SUPPLY: return "air_system.supply_pressure";
	case BC_LIM_RATING: return "hydraulics.max_pressure";
	case BC_LIM_PEDAL: return "--pedal-force-limit";
	default: return "none";
	}
}

int bc_cli_check_over_limit(struct bc_cli *c, const char *what, double pa, double p_max, enum bc_limited_by by, bool allow)
{
	if (allow || !(pa > p_max * (1 + 1e-12)))
		return 0;
	bc_err_set(&c->e, "%s: %.6g kPa is above the %.6g kPa the system can make (%s); "
		   "--allow-over-limit computes it anyway", what, pa / 1e3, p_max / 1e3, bc_cli_limit_source(by));
	return -1;
}

void bc_cli_valve_kind(struct bc_cli *c, struct bc_onode *o, struct bc_onode *kp, const struct bc_vehicle *v,
		       const struct bc_requirement *reqs, size_t nreqs)
{
	static const char *const types[] = { "fixed", "load-sensing", "inertia" };
	const struct bc_valve *vl = &v->valve;
	struct bc_doc *d = &c->doc;
	struct bc_onode *arr;
	bool fixed = !vl->present || vl->type == BC_VALVE_FIXED;
	size_t i, k;

	bc_out_str(d, o, "type", "Type", vl->present ? types[vl->type] : "none");
	if (fixed)
		bc_out_json_only(o); /* the fixed valve's table keeps its lines */
	if (fixed)
		return;
	if (vl->type == BC_VALVE_INERTIA) {
		bc_out_num(d, o, "cut_in", "Cut-in deceleration", BC_Q_Z, 4, vl->cut_in_z);
		bc_out_num(d, o, "time_constant", "Time constant (simulate)", BC_Q_TIME, 3, vl->time_constant_s);
	} else {
		arr = bc_out_arr(d, o, "knee_points", "Knee against the sensed static rear load");
		for (i = 0; i < 2; i++) {
			struct bc_onode *row = bc_out_row(d, arr);

			bc_out_num(d, row, "rear_load", "rear load", BC_Q_FORCE, 1, vl->sense_load_n[i]);
			bc_out_num(d, row, "pressure", "knee", BC_Q_PRESSURE, 1, vl->sense_knee_pa[i]);
		}
	}
	/* each load condition's own knee (the requirements' loads, else all) */
	arr = bc_out_arr(d, kp, "knee_pressures", "Knee at each load");
	for (k = 0; k < v->nloads; k++) {
		struct bc_onode *row;
		bool used = nreqs == 0;

		for (i = 0; i < nreqs; i++)
			used = used || reqs[i].load == k;
		if (!used)
			continue;
		row = bc_out_row(d, arr);
		bc_out_str(d, row, "load", "load", v->loads[k].name);
		bc_out_num(d, row, "rear_load", "static rear load", BC_Q_FORCE, 1, v->loads[k].static_n[1]);
		bc_out_num(d, row, "pressure", "knee", BC_Q_PRESSURE, 1, bc_valve_knee_at(v, &v->loads[k]));
	}
}

int bc_cli_failure(struct bc_cli *c, const char *opt, const char *arg, enum bc_brake_state *state)
{
	const struct bc_vehicle *v = &c->vdoc.v;
	int j;

	if (strcmp(arg, "front") == 0 || strcmp(arg, "rear") == 0) {
		*state = arg[0] == 'f' ? BC_STATE_FAIL_FRONT : BC_STATE_FAIL_REAR;
		return 0;
	}
	for (j = 0; j < v->naxles; j++)
		if (strcmp(arg, v->axle[j].name) == 0) {
			*state = BC_STATE_FAIL_AXLE(j);
			return 0;
		}
	bc_err_set(&c->e, "%s: expected front, rear or an axle's name, got '%.40s'", opt, arg);
	return -1;
}

const char *bc_cli_failure_name(const struct bc_cli *c, enum bc_brake_state s, char *buf, size_t len)
{
	if (s == BC_STATE_FAIL_FRONT || s == BC_STATE_FAIL_REAR)
		return s == BC_STATE_FAIL_FRONT ? "front" : "rear";
	snprintf(buf, len, "axle %s", c->vdoc.v.axle[(int)s - BC_STATE_FAIL_AXLE0].name);
	return buf;
}

struct bc_onode *bc_cli_axle_rows(struct bc_cli *c, struct bc_onode *obj, const char *label, const double *pressure_pa,
				  const enum bc_limited_by *by, const double *force_n, const bool *locked)
{
	struct bc_doc *d = &c->doc;
	struct bc_onode *arr = bc_out_arr(d, obj, "axles", label);
	int i;

	for (i = 0; i < c->vdoc.v.naxles; i++) {
		struct bc_onode *row = bc_out_row(d, arr);

		bc_out_str(d, row, "name", "Axle", c->vdoc.v.axle[i].name);
		if (bc_is_combination(&c->vdoc.v)) /* SPEC 4.15: each axle with its unit */
			bc_out_str(d, row, "unit", "Unit", c->vdoc.v.unit[c->vdoc.v.axle[i].unit].name);
		bc_out_num(d, row, "pressure", "Pressure", BC_Q_PRESSURE, 1, pressure_pa[i]);
		bc_out_str(d, row, "limited_by", "Limited by", bc_limited_by_str(by[i]));
		if (force_n) {
			/* SPEC 4.14: JSON only, the table keeps its three columns */
			bc_out_num(d, row, "force", "Force", BC_Q_FORCE, 1, force_n[i]);
			bc_out_json_only(row);
			bc_out_bool(d, row, "locked", "Locked", locked[i]);
			bc_out_json_only(row);
		}
	}
	return arr;
}

void bc_cli_axle_table(struct bc_cli *c, struct bc_onode *row, const char *const *keys, const enum bc_qty *qty, int ncol,
		       const double *const *cols)
{
	struct bc_doc *d = &c->doc;
	struct bc_onode *arr;
	int i, k;

	if (!bc_cli_axle_groups(c))
		return; /* JSON only (and CSV's column groups): nothing to build for a table */
	arr = bc_out_arr(d, row, "axles", "axles");
	bc_out_json_only(row);
	for (i = 0; i < c->vdoc.v.naxles; i++) {
		struct bc_onode *r = bc_out_row(d, arr);

		bc_out_str(d, r, "name", "axle", c->vdoc.v.axle[i].name);
		if (bc_is_combination(&c->vdoc.v))
			bc_out_str(d, r, "unit", "unit", c->vdoc.v.unit[c->vdoc.v.axle[i].unit].name);
		for (k = 0; k < ncol; k++)
			bc_out_num(d, r, keys[k], keys[k], qty[k], 4, cols[k][i]);
	}
}

int bc_cli_mu_list(struct bc_cli *c, const char *arg, double *mu, size_t max, size_t *n)
{
	char buf[512], *tok, *save = NULL;

	if (strlen(arg) >= sizeof buf) {
		bc_err_set(&c->e, "--mu: list too long");
		return -1;
	}
	memcpy(buf, arg, strlen(arg) + 1);
	for (tok = strtok_r(buf, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
		if (*n >= max) {
			bc_err_set(&c->e, "--mu: at most %zu values", max);
			return -1;
		}
		if (bc_cli_num(c, "--mu", tok, 1e-6, 10, &mu[*n]))
			return -1;
		(*n)++;
	}
	if (!*n) {
		bc_err_set(&c->e, "--mu: give a comma-separated list, e.g. 0.3,0.81");
		return -1;
	}
	return 0;
}

int bc_cli_category(struct bc_cli *c, const char *opt, const char *arg, int *category)
{
	*category = bc_category_parse(arg);
	if (*category == BC_CAT_NONE) {
		bc_err_set(&c->e, "%s: expected M1, M2, M3, N1, N2 or N3, got '%s'", opt, arg);
		return -1;
	}
	return 0;
}

int bc_cli_pedal_pressure(struct bc_cli *c, const char *what, const char *opt, double pedal_n, double *pa)
{
	const struct bc_vehicle *v = &c->vdoc.v;

	if (!v->hyd.present)
		return bc_cli_needs(c, what, "hydraulics"), -1;
	if (v->hyd.booster.present && isnan(v->hyd.booster.ratio))
		return bc_cli_needs(c, what, "hydraulics.booster.ratio"), -1;
	if (!(pedal_n >= 0) || bc_line_pressure(&v->hyd, pedal_n, pa) != BC_OK) {
		bc_err_set(&c->e, "%s: must be >= 0", opt);
		return -1;
	}
	return 0;
}
