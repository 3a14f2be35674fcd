/* Command line: a table-driven dispatcher and one cmd_<name>.c per subcommand. */
#ifndef BC_CLI_H
#define BC_CLI_H

#include <stdint.h>
#include <stdio.h>

#include "bc_core.h"
#include "diag.h"
#include "output.h"
#include "units.h"
#include "vehicle_load.h"

#define BC_MAX_SETS 256

/* Exit statuses (SPEC 5). */
enum { BC_EXIT_OK = 0, BC_EXIT_FAIL = 1, BC_EXIT_USAGE = 2 };

struct bc_cli {
	FILE *out, *err;
	enum bc_format fmt;
	enum bc_units units;
	const char *load_name;
	const char *sets[BC_MAX_SETS];
	size_t nsets;
	const char *vehicle_path;
	struct bc_vehicle_doc vdoc;
	bool have_vehicle;
	size_t load_idx;
	const struct bc_load *load;
	struct bc_doc doc;
	struct bc_err e;
	unsigned seen_global;
	bool vehicle_optional; /* the command may run without a VEHICLE operand */
	bool raw_output;       /* the command wrote its own output (SVG), not c->doc */
	bool warned;           /* a once-per-run warning was given (falling_load) */
	const char *cmd_name;  /* the subcommand ("diagram", ...) */
	const char *output;    /* -o FILE (SPEC 4.18): NULL or "-" for stdout */
	bool fmt_given;        /* -f was given: it wins over -o's extension */
	bool output_ext_fmt;   /* the format came from -o FILE's extension */
	const char *table;     /* --table NAME (SPEC 4.18) */
	bool capture;          /* a report's part: its document is kept, not written */
	void *keep;            /* the report's parts: they back c->doc until it is written */
};

/* A subcommand option: long name, whether it takes a value, and an id. */
struct bc_optdef {
	const char *name;
	int has_arg;
	int id;
};

/* A command's option table; the dispatcher reads it for shell completion. */
struct bc_optset {
	const struct bc_optdef *defs;
	size_t n;
};
#define BC_OPTSET(tbl) { tbl, sizeof tbl / sizeof tbl[0] }

extern const struct bc_optset bc_global_optset;
extern const struct bc_optset bc_show_optset, bc_stop_optset, bc_ideal_optset, bc_efficiency_optset,
	bc_proportion_optset, bc_booster_optset, bc_size_optset, bc_retarder_optset, bc_check_optset, bc_diagram_optset,
	bc_simulate_optset, bc_air_optset, bc_bias_optset, bc_thermal_optset, bc_report_optset;

/* An option that may be given more than once (its id carries this bit). */
#define BC_OPT_MULTI 0x100

/* Monte Carlo options shared by efficiency and proportion (SPEC 4.11). */
enum { BC_O_MC = 20, BC_O_SEED, BC_O_JOBS, BC_O_NOPCT, BC_O_TOL = 24 | BC_OPT_MULTI };
#define BC_MC_OPTDEFS                                                                                  \
	{ "monte-carlo", 1, BC_O_MC }, { "seed", 1, BC_O_SEED }, { "jobs", 1, BC_O_JOBS },             \
	{ "no-percentiles", 0, BC_O_NOPCT }, { "tolerance", 1, BC_O_TOL }
#define BC_MC_USAGE "[--monte-carlo N [--seed S] [-j|--jobs N] [--no-percentiles] [--tolerance PATH=SPEC]...]"
struct bc_mc_opts {
	unsigned seen;          /* BC_O_* bits given */
	uint64_t n, seed;
	int threads;
	bool percentiles;
	const char *tol[BC_MAX_TOL];
	size_t ntol;
};
struct bc_mc_run;
void bc_cli_mc_init(struct bc_mc_opts *m);
/* 1 when id is not a Monte Carlo option, 0 when taken, -1 on error. */
int bc_cli_mc_opt(struct bc_cli *c, struct bc_mc_opts *m, int id, const char *opt, const char *arg);
/* After parsing: the MC-only options without --monte-carlo are a usage error;
 * apply --tolerance (allow_absent: see bc_tolerance_option) and refresh the
 * nominals. 0, or -1 with c->e set. */
int bc_cli_mc_setup(struct bc_cli *c, struct bc_mc_opts *m, bool allow_absent);
/* Fill the run's common inputs. */
void bc_cli_mc_run_init(struct bc_cli *c, const struct bc_mc_opts *m, struct bc_mc_run *r);
/* The first row of the document's array `key` (NULL when none). */
struct bc_onode *bc_cli_rows(struct bc_cli *c, const char *key);
/* The document's monte_carlo: {samples, seed, threads, seconds}. */
void bc_cli_mc_report(struct bc_cli *c, const struct bc_mc_opts *m, const struct bc_mc_run *r);

/* Called for each command option with its id, its name ("--speed") and value. */
typedef int (*bc_opt_fn)(struct bc_cli *c, void *state, int id, const char *opt, const char *arg);

/* Parse argv (global and command options, one VEHICLE operand), then load the
 * vehicle and select the load. Every option but --set may be given once; the
 * ids seen are recorded as bits in *seen. Returns 0, or -1 with c->e set. */
int bc_cli_parse(struct bc_cli *c, int argc, char **argv, const struct bc_optdef *defs, size_t ndefs,
		 bc_opt_fn on_opt, void *state, unsigned *seen);
/* Was option id given? args points to a struct with an `unsigned seen` member. */
#define BC_SEEN(args, id) ((((args)->seen) >> (id)) & 1u)
/* Option value as a quantity of a dimension; -1 with c->e naming the option. */
int bc_cli_qty(struct bc_cli *c, const char *opt, const char *arg, struct bc_dim dim, unsigned flags,
	       double *out);
int bc_cli_num(struct bc_cli *c, const char *opt, const char *arg, double lo, double hi, double *out);
/* Error naming a subcommand and the vehicle key it needs. */
int bc_cli_needs(struct bc_cli *c, const char *cmd, const char *key);
/* Resolve a sensing valve's knee for the selected load (and the wet-road
 * valve's state); the loader and the parser call it, and so must a command
 * that changes the valve or engages the wet-road valve. */
void bc_cli_valve_at_load(struct bc_cli *c);
/* The achievable application pressure (SPEC 4.13) for a command; pedal_n > 0
 * adds a pedal-force limit. -1 with c->e set when the limit needs a key. */
int bc_cli_pressure_limit(struct bc_cli *c, const char *cmd, double pedal_n, double *p_max, enum bc_limited_by *by);
/* Where a limit comes from, for messages: "air_system.supply_pressure", ... */
const char *bc_cli_limit_source(enum bc_limited_by by);
/* An explicit constant application pressure above p_max: -1 with c->e naming
 * the limit unless allow (--allow-over-limit). */
int bc_cli_check_over_limit(struct bc_cli *c, const char *what, double pa, double p_max, enum bc_limited_by by, bool allow);
/* A valve's type and, for sensing types, its parameters into o and the knee
 * at each load (the requirements' loads when nreqs > 0) into kp as
 * knee_pressures (SPEC 4.13). */
void bc_cli_valve_kind(struct bc_cli *c, struct bc_onode *o, struct bc_onode *kp, const struct bc_vehicle *v,
		       const struct bc_requirement *reqs, size_t nreqs);
/* --circuit-failure's argument, after the vehicle is read: front or rear
 * fails that circuit (every axle whose brakes are on it), an axle's name
 * that one axle (SPEC 4.14); -1 with c->e naming the option otherwise. */
int bc_cli_failure(struct bc_cli *c, const char *opt, const char *arg, enum bc_brake_state *state);
/* "front", "rear" or "axle NAME" for a failed state (buf holds the last). */
const char *bc_cli_failure_name(const struct bc_cli *c, enum bc_brake_state s, char *buf, size_t len);
/* SPEC 4.13's axles array [{name, pressure, limited_by}] into obj, with
 * 4.14's force and locked (JSON only) when force_n is given. */
struct bc_onode *bc_cli_axle_rows(struct bc_cli *c, struct bc_onode *obj, const char *label, const double *pressure_pa,
				  const enum bc_limited_by *by, const double *force_n, const bool *locked);
/* SPEC 4.14's per-axle array of a row, in JSON only (tables and CSV keep
 * their columns; nothing is built for them): [{name, keys[k]: vals[k *
 * BC_MAX_AXLES + axle]}]. */
void bc_cli_axle_table(struct bc_cli *c, struct bc_onode *row, const char *const *keys, const enum bc_qty *qty, int ncol,
		       const double *const *cols);
/* SPEC 4.15, a combination's rows (nothing otherwise): the couplings' H and
 * V at the axle forces force_n and deceleration z (JSON `couplings`; with
 * columns, tables and CSV get H_UNIT and V_UNIT columns, else a table), and
 * each unit's force, ground load and braking coefficient (JSON `units`). */
void bc_cli_couplings(struct bc_cli *c, struct bc_onode *row, const double *force_n, double z, bool columns);
/* The same from an ideal point's couplings. */
void bc_cli_couplings_of(struct bc_cli *c, struct bc_onode *row, const double *h_n, const double *v_n, bool columns);
/* SPEC 4.15: the order in which the axles lock on a friction (lock
 * pressures; NaN never), each with its consequence: JSON `lock_order`,
 * tables and CSV a "lock order" column of names. Nothing for one vehicle. */
void bc_cli_lock_order(struct bc_cli *c, struct bc_onode *row, const double *lock_pressure_pa);
/* Refuse a subcommand a combination does not support (SPEC 4.15): -1 with
 * c->e set on a combination, 0 otherwise. */
int bc_cli_no_combination(struct bc_cli *c, const char *what);
/* --wet-road: engage the file's wet-road valve; -1 with c->e when it has none. */
int bc_cli_wet_road(struct bc_cli *c, const char *cmd);
/* Write buf to path atomically (SPEC 4.18): a temporary file beside it with
 * the mode a plain create gives, renamed over it; a device or pipe is
 * written in place. NULL or "-" is c->out. 0, or -1 with c->e set and path
 * as it was. */
int bc_cli_write_file(struct bc_cli *c, const char *path, const char *buf, size_t len);
/* Build SPEC 4.14's per-axle arrays: for JSON, and for CSV's column groups
 * in a file of the axles form (SPEC 4.18). */
#define bc_cli_axle_groups(c) ((c)->fmt == BC_FMT_JSON || ((c)->fmt == BC_FMT_CSV && (c)->doc.axle_groups))
/* Steps of a sweep: i*step for i = from..n with the last <= max (1e-9 slack). */
long bc_cli_steps(struct bc_cli *c, double step, double max, const char *what);
/* The i-th value of a sweep of that step: i times the decimal it prints as
 * (SPEC 4.18). */
double bc_cli_step_value(long i, double step);
/* A quantity option with its decimal as written (a grid's step). */
int bc_cli_qty_dec(struct bc_cli *c, const char *opt, const char *arg, struct bc_dim dim, unsigned flags,
		   double *out, struct bc_qdec *dec);
/* SPEC 4.18's grid of a dimensional sweep from one step: without a step,
 * the round step in the -u system's display unit of q (the smallest {1, 2,
 * 2.5, 5} 10^k at least R/20, R the end if given, else r_si); the rows: to a
 * given end, else the smallest whole number of steps at or beyond r_si with
 * none beyond cap_si (infinite: none). Sets the document's grid unit; the
 * number of rows, or -1 with c->e set. */
long bc_cli_grid(struct bc_cli *c, enum bc_qty q, double r_si, double cap_si, bool step_given, bool end_given,
		 double end_si, struct bc_qdec *step, const char *what);

/* cli_speed.c: the load at --speed V (SPEC 4.17), or -1 with c->e set;
 * the aero terms at that speed as an object "aero" of o (JSON only unless
 * table: o is the document's root). */
int bc_cli_load_at_speed(struct bc_cli *c, const struct bc_load *ld, double speed_mps, struct bc_load *out,
			 struct bc_speed_terms *t);
void bc_cli_speed_aero(struct bc_cli *c, struct bc_onode *o, const struct bc_speed_terms *t, bool table);
/* --gear N: a whole number in 1..BC_MAX_GEARS; the vehicle's driveline has
 * that gear; the driveline's force alone does not lock a driven axle on mu
 * at v_hi or just above v_lo (SPEC 4.17). 0, or -1 with c->e set. */
int bc_cli_gear_opt(struct bc_cli *c, const char *opt, const char *arg, int *gear);
int bc_cli_gear_check(struct bc_cli *c, int gear);
int bc_cli_gear_locks(struct bc_cli *c, const struct bc_vehicle *v, int gear, double mu, double v_hi, double v_lo);
/* --category's value (SPEC 4.16): M1 .. N3; -1 with c->e naming the option. */
int bc_cli_category(struct bc_cli *c, const char *opt, const char *arg, int *category);
/* The line pressure a pedal force makes through the pedal, booster and
 * master cylinder (SPEC 4.6); what names the command for a missing key
 * ("stop --pedal-force"), opt the option. -1 with c->e set. */
int bc_cli_pedal_pressure(struct bc_cli *c, const char *what, const char *opt, double pedal_n, double *pa);
/* --mu 0.3,0.81: values in [1e-6, 10] appended to mu[*n], at most max. */
int bc_cli_mu_list(struct bc_cli *c, const char *arg, double *mu, size_t max, size_t *n);
int bc_main(int argc, char **argv, FILE *out, FILE *err);
/* A subcommand run in the process (the report's parts): its document and
 * vehicle, freed by bc_capture_free; raw when it wrote its own output (SVG)
 * to out. */
struct bc_capture {
	struct bc_doc doc;
	struct bc_vehicle_doc vdoc;
	bool have_vehicle, raw;
};
/* bc_main, with the document kept in *cap instead of written when cap is
 * given (-o is then ignored: the caller writes). */
int bc_run(int argc, char **argv, FILE *out, FILE *err, struct bc_capture *cap);
void bc_capture_free(struct bc_capture *cap);

/* Subcommands. */
int cmd_show(struct bc_cli *c, int argc, char **argv);
int cmd_stop(struct bc_cli *c, int argc, char **argv);
int cmd_ideal(struct bc_cli *c, int argc, char **argv);
int cmd_efficiency(struct bc_cli *c, int argc, char **argv);
int cmd_booster(struct bc_cli *c, int argc, char **argv);
int cmd_size(struct bc_cli *c, int argc, char **argv);
int cmd_proportion(struct bc_cli *c, int argc, char **argv);
int cmd_retarder(struct bc_cli *c, int argc, char **argv);
int cmd_check(struct bc_cli *c, int argc, char **argv);
int cmd_diagram(struct bc_cli *c, int argc, char **argv);
int cmd_simulate(struct bc_cli *c, int argc, char **argv);
int cmd_air(struct bc_cli *c, int argc, char **argv);
int cmd_bias(struct bc_cli *c, int argc, char **argv);
int cmd_thermal(struct bc_cli *c, int argc, char **argv);
int cmd_report(struct bc_cli *c, int argc, char **argv);
/* The report's parts, after its document is written (c->keep). */
void bc_report_free(void *state);

#endif
