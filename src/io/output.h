/* One output layer for every subcommand: a command builds a document of named
 * values (with their quantity kind and table precision), objects and row
 * tables; the writers render it as an aligned table, RFC 4180 CSV or JSON.
 * Only the writers know about --units. */
#ifndef BC_OUTPUT_H
#define BC_OUTPUT_H

#include <stdbool.h>
#include <stdio.h>

enum bc_qty {
	BC_Q_NONE, BC_Q_COUNT, BC_Q_Z, BC_Q_PERCENT, BC_Q_LENGTH, BC_Q_SHORT, BC_Q_MASS,
	BC_Q_FORCE, BC_Q_PRESSURE, BC_Q_SPEED, BC_Q_ACCEL, BC_Q_TIME, BC_Q_ENERGY, BC_Q_POWER,
	BC_Q_GAIN, BC_Q_DRAG, BC_Q_VOLUME, BC_Q_PRESS_PER_FORCE, BC_Q_ACCEL_PER_FORCE,
	BC_Q_TORQUE, BC_Q_TEMP, BC_Q_HEAT, BC_Q_NQTY
};
enum bc_units { BC_UNITS_SI, BC_UNITS_US };
enum bc_format { BC_FMT_TABLE, BC_FMT_CSV, BC_FMT_JSON, BC_FMT_HTML /* report only */ };

/* The longest --table name and dotted CSV column key. */
#define BC_TABLE_NAME_MAX 160

enum bc_otype { BC_O_OBJ, BC_O_ARR, BC_O_NUM, BC_O_STR, BC_O_BOOL };

/* 48 bytes: a 100,000-row table has a million of them. The union holds what
 * the type has: a number, a string, a bool, or the children of an object or
 * array (read a member only for its type). */
struct bc_onode {
	unsigned char t;   /* enum bc_otype */
	unsigned char q;   /* enum bc_qty */
	signed char prec;
	bool b;
	bool json_only;    /* tables and CSV leave it out */
	bool table_only;   /* JSON leaves it out (a table's flattened column) */
	bool grid;         /* a grid coordinate or a typed value (SPEC 4.18) */
	char *key;
	const char *label; /* static text */
	struct bc_onode *next;
	union {
		double num;    /* NaN: null */
		char *str;
		struct {
			struct bc_onode *child, *last;
		};
	};
};

#define BC_KEY_CACHE 64
struct bc_doc {
	struct bc_onode root;
	const char *key_src[BC_KEY_CACHE]; /* the callers' key pointers ... */
	char *key_copy[BC_KEY_CACHE];      /* ... and the document's copies */
	bool oom;
	/* CSV's table (SPEC 4.18): the dotted key path of an array of objects,
	 * or "summary" (NULL: summary); pick (--table NAME) wins over main and
	 * also makes the aligned table print that one table. */
	const char *main_table, *pick;
	/* per-axle arrays of rows (axles, couplings, units), JSON only in the
	 * two-axle form, become CSV column groups (a file of the axles form) */
	bool axle_groups;
	/* SI per unit of the grid's (or typed value's) unit: a CSV column in
	 * it or a power-of-ten multiple shows the decimal itself (0: none) */
	double grid_unit_si;
	/* the document's top-level `axles` is a table of its own (show) */
	bool axles_table;
	struct bc_chunk *chunks; /* nodes and strings live here, freed together */
	size_t used;             /* bytes used in the newest chunk */
};

void bc_doc_init(struct bc_doc *d);
/* A copy of s that lives as long as the document (a label built at run time);
 * NULL when out of memory (the document is marked). */
const char *bc_doc_keep(struct bc_doc *d, const char *s);
void bc_doc_free(struct bc_doc *d);

/* Builders. key is copied; label is the table heading (static). On allocation
 * failure the document is marked and the call returns NULL / does nothing. */
void bc_out_num(struct bc_doc *d, struct bc_onode *obj, const char *key, const char *label,
		enum bc_qty q, int prec, double si_value);
void bc_out_str(struct bc_doc *d, struct bc_onode *obj, const char *key, const char *label,
		const char *s);
void bc_out_bool(struct bc_doc *d, struct bc_onode *obj, const char *key, const char *label, bool b);
struct bc_onode *bc_out_obj(struct bc_doc *d, struct bc_onode *obj, const char *key, const char *label);
struct bc_onode *bc_out_arr(struct bc_doc *d, struct bc_onode *obj, const char *key, const char *label);
struct bc_onode *bc_out_row(struct bc_doc *d, struct bc_onode *arr);
/* Mark obj's last member as JSON only: tables and CSV leave it out (a key
 * added to a contract whose table and CSV bytes must not change). */
void bc_out_json_only(struct bc_onode *obj);
/* A member key of obj whose members are src's (src must outlive d): the
 * report holds each part's document as it is. */
struct bc_onode *bc_out_graft(struct bc_doc *d, struct bc_onode *obj, const char *key, const char *label,
			      const struct bc_doc *src);
/* Mark obj's last member as a grid coordinate, or a value typed in the
 * document's grid unit (d->grid_unit_si). */
void bc_out_grid(struct bc_onode *obj);
/* Mark obj's last member as tables' and CSV's only: JSON has it nested. */
void bc_out_table_only(struct bc_onode *obj);

/* Is name a table of the document (or "summary")? */
bool bc_doc_has_table(const struct bc_doc *d, const char *name);
/* The document's tables, ", "-separated, into buf ("summary" last). */
void bc_doc_table_names(const struct bc_doc *d, char *buf, size_t len);

/* A table of the report's HTML (SPEC 4.18): the flattened columns of an
 * array of objects, or of an object's scalars as one record (root: a
 * document's root, its per-axle arrays column groups), over the members
 * JSON holds. */
struct bc_ftable;
enum bc_fcell { BC_FC_NULL, BC_FC_NUM, BC_FC_BOOL, BC_FC_TEXT };
/* Is arr an array of objects that is a table of its own (not a per-axle
 * array's column group)? at_root: a member of the document's root. */
bool bc_doc_is_table(const struct bc_doc *d, const struct bc_onode *arr, bool at_root);
struct bc_ftable *bc_ftable_open(const struct bc_doc *d, const struct bc_onode *n, bool root);
size_t bc_ftable_ncol(const struct bc_ftable *t);
const char *bc_ftable_key(const struct bc_ftable *t, size_t i);
const char *bc_ftable_unit(const struct bc_ftable *t, size_t i, enum bc_units u);
/* Take one record: a row of the array, or the object itself. */
void bc_ftable_fill(struct bc_ftable *t, const struct bc_onode *row, bool root);
/* Cell i of the record: text as the table format shows it (-u), value as
 * JSON holds it (SI, shortest; booleans true/false; a joined list). */
enum bc_fcell bc_ftable_cell(const struct bc_ftable *t, size_t i, enum bc_units u, char *text, size_t tl, char *value,
			     size_t vl);
void bc_ftable_close(struct bc_ftable *t);

/* Render. Returns 0, or -1 when the document ran out of memory. */
int bc_doc_write(FILE *f, const struct bc_doc *d, enum bc_format fmt, enum bc_units u);

/* Display unit of a quantity kind: symbol and SI value of one display unit
 * (BC_Q_TEMP, an absolute temperature, also has an offset: bc_qty_display). */
const char *bc_qty_unit(enum bc_qty q, enum bc_units u, double *si_per_unit);
/* An SI value in the display unit: (x - offset) / si_per_unit. */
double bc_qty_display(enum bc_qty q, enum bc_units u, double si_value);
/* Shortest "%.Ng" that reads back as the same double. */
void bc_fmt_double(char *buf, size_t len, double x);

#endif
