/* Building blocks of the design-review report's HTML (SPEC 4.18): escaped
 * text, the style sheet, a part's result as data tables, and a diagram's SVG
 * inline. The document is polyglot: well-formed XML as well as HTML5. */
#ifndef BC_HTML_H
#define BC_HTML_H

#include <stdio.h>

#include "output.h"

/* Text or an attribute value, escaped (& < > " '). */
void bc_html_esc(FILE *f, const char *s);
/* A JSON Pointer's reference token (RFC 6901: ~ is ~0, / is ~1), escaped. */
void bc_html_pointer_token(char *buf, size_t len, const char *key);
/* The one style sheet: the page, print (A4), and the diagrams' classes
 * scoped to svg.diagram. */
void bc_html_style(FILE *f);
/* A part's result (an object of document d at JSON Pointer pointer) as
 * tables: its scalars (nested objects dotted, per-axle arrays as column
 * groups) in one "data scalars" table, then every table in it, each with
 * its own pointer. Timings (monte_carlo.threads and .seconds,
 * optimizer.wall_time) are left out: the same inputs give the same bytes. */
void bc_html_result(FILE *f, const struct bc_doc *d, const struct bc_onode *result, const char *pointer,
		    const char *caption, enum bc_units u);
/* One table of an array of objects at pointer (rows: the array's objects;
 * nested tables left to the caller). */
void bc_html_table(FILE *f, const struct bc_doc *d, const struct bc_onode *arr, const char *pointer,
		   const char *caption, enum bc_units u);
/* One data cell of key from record row (flattened as the tables are), or
 * null with "-" when row is NULL or lacks it. */
void bc_html_cell(FILE *f, const struct bc_doc *d, const struct bc_onode *row, const char *key, enum bc_units u);
/* A diagram's SVG (the diagram subcommand's bytes) inline: <svg
 * class="diagram" data-kind role="img" aria-label>, its <title> and <desc>
 * first, then the diagram's content with classes and data attributes
 * unchanged, ids (and their references) prefixed with prefix-, no <style>.
 * -1 when svg is not a diagram's. */
int bc_html_svg(FILE *f, const char *svg, size_t len, const char *prefix, const char *kind, const char *title,
		const char *desc);

#endif
