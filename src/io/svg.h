/* A small SVG writer for diagrams (SPEC 4.12): plain text, escaped, with the
 * data of every series in SI units beside its pixels (data-points). */
#ifndef BC_SVG_H
#define BC_SVG_H

#include <stdio.h>

#include "bc_core.h"

/* Root element with the namespace, viewBox and the style sheet. */
void bc_svg_begin(FILE *f, double width, double height);
void bc_svg_end(FILE *f);
/* The diagrams' style sheet (one rule a line), for a document that inlines them. */
const char *bc_svg_style(void);
/* Text with XML escaping; anchor start|middle|end; rotate in degrees about (x, y). */
void bc_svg_text(FILE *f, double x, double y, const char *cls, const char *anchor, double rotate, const char *text);
void bc_svg_line(FILE *f, double x1, double y1, double x2, double y2, const char *cls);
/* The plot area: one rect with the SI data values at its edges, and a
 * clipPath of the same rectangle with id "plot-clip". */
void bc_svg_plot_area(FILE *f, const struct bc_axis *ax, const struct bc_axis *ay);

/* A data series: tag "polyline", "polygon" or "path" (a closed marker
 * around the single point for "path"); NaN mu or z leave that attribute out. */
struct bc_svg_series {
	const char *tag, *cls, *load;
	double mu, z;
	const double *x, *y;
	size_t n;
	const char *axle;  /* data-axle (SPEC 4.14); NULL: none */
};
void bc_svg_series(FILE *f, const struct bc_svg_series *s, const struct bc_axis *ax, const struct bc_axis *ay);
/* XML-escaped text into f (& < > " '). */
void bc_svg_escape(FILE *f, const char *s);

#endif
