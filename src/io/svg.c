/* SVG writer (SPEC 4.12). */
#include <math.h>
#include <string.h>

#include "svg.h"

static const char style[] =
	"text { font-family: sans-serif; font-size: 13px; fill: #222; }\n"
	".title { font-size: 16px; font-weight: bold; }\n"
	".axis { stroke: #222; stroke-width: 1; }\n"
	".grid { stroke: #ddd; stroke-width: 1; }\n"
	".plot-area { fill: none; stroke: #222; stroke-width: 1; }\n"
	".ideal, .legend-ideal { fill: none; stroke: #1f77b4; stroke-width: 2.5; }\n"
	".installed, .legend-installed { fill: none; stroke: #d62728; stroke-width: 2.5; }\n"
	".knee, .legend-knee { fill: #d62728; stroke: #d62728; }\n"
	".lockup-front, .legend-lockup-front { fill: none; stroke: #2ca02c; stroke-width: 1.5; }\n"
	".lockup-rear, .legend-lockup-rear { fill: none; stroke: #9467bd; stroke-width: 1.5; }\n"
	".z-line, .legend-z-line { fill: none; stroke: #999; stroke-width: 1; stroke-dasharray: 4 3; }\n"
	".triangle.pass, .legend-triangle-pass { fill: #2ca02c; fill-opacity: 0.25; stroke: #2ca02c; }\n"
	".triangle.fail, .legend-triangle-fail { fill: #d62728; fill-opacity: 0.25; stroke: #d62728; }\n"
	".adhesion-front, .legend-adhesion-front { fill: none; stroke: #2ca02c; stroke-width: 2.5; }\n"
	".adhesion-rear, .legend-adhesion-rear { fill: none; stroke: #9467bd; stroke-width: 2.5; }\n"
	".corridor, .legend-corridor { fill: none; stroke: #ff7f0e; stroke-width: 1.5; stroke-dasharray: 6 3; }\n"
	".efficiency-front, .legend-efficiency-front { fill: none; stroke: #2ca02c; stroke-width: 2; }\n"
	".efficiency-rear, .legend-efficiency-rear { fill: none; stroke: #9467bd; stroke-width: 2; }\n"
	".efficiency-vehicle, .legend-efficiency-vehicle { fill: none; stroke: #222; stroke-width: 3; }\n"
	".coefficient, .legend-coefficient { fill: none; stroke-width: 2; }\n"
	".load1 { stroke-dasharray: 8 4; }\n"
	".load2 { stroke-dasharray: 2 3; }\n";

void bc_svg_escape(FILE *f, const char *s)
{
	for (; *s; s++) {
		switch (*s) {
		case '&': fputs("&amp;", f); break;
		case '<': fputs("&lt;", f); break;
		case '>': fputs("&gt;", f); break;
		case '"': fputs("&quot;", f); break;
		case '\'': fputs("&apos;", f); break;
		default:
			/* control characters are not allowed in XML 1.0 */
			if ((unsigned char)*s < 0x20 && *s != '\t' && *s != '\n')
				fputc('?', f);
			else
				fputc(*s, f);
		}
	}
}

const char *bc_svg_style(void)
{
	return style;
}

void bc_svg_begin(FILE *f, double width, double height)
{
	fprintf(f, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
		   "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"%.0f\" height=\"%.0f\" "
		   "viewBox=\"0 0 %.0f %.0f\">\n<style>\n%s</style>\n"
		   "<rect x=\"0\" y=\"0\" width=\"%.0f\" height=\"%.0f\" fill=\"#fff\"/>\n",
		width, height, width, height, style, width, height);
}

void bc_svg_end(FILE *f)
{
	fputs("</svg>\n", f);
}

void bc_svg_text(FILE *f, double x, double y, const char *cls, const char *anchor, double rotate, const char *text)
{
	fprintf(f, "<text x=\"%.2f\" y=\"%.2f\" text-anchor=\"%s\"", x, y, anchor);
	if (cls)
		fprintf(f, " class=\"%s\"", cls);
	if (rotate > 0 || rotate < 0)
		fprintf(f, " transform=\"rotate(%.0f %.2f %.2f)\"", rotate, x, y);
	fputc('>', f);
	bc_svg_escape(f, text);
	fputs("</text>\n", f);
}

void bc_svg_line(FILE *f, double x1, double y1, double x2, double y2, const char *cls)
{
	fprintf(f, "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" class=\"%s\"/>\n", x1, y1, x2, y2, cls);
}

void bc_svg_plot_area(FILE *f, const struct bc_axis *ax, const struct bc_axis *ay)
{
	double x = fmin(ax->p0, ax->p1), y = fmin(ay->p0, ay->p1);
	double w = fabs(ax->p1 - ax->p0), h = fabs(ay->p1 - ay->p0);

	fprintf(f, "<clipPath id=\"plot-clip\"><rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\"/></clipPath>\n",
		x, y, w, h);
	fprintf(f, "<rect class=\"plot-area\" x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" "
		   "data-x0=\"%.10g\" data-x1=\"%.10g\" data-y0=\"%.10g\" data-y1=\"%.10g\"/>\n",
		x, y, w, h, ax->d0, ax->d1, ay->d0, ay->d1);
}

void bc_svg_series(FILE *f, const struct bc_svg_series *s, const struct bc_axis *ax, const struct bc_axis *ay)
{
	size_t i;

	if (s->n == 0)
		return;
	fprintf(f, "<%s class=\"%s\"", s->tag, s->cls);
	if (s->load) {
		fputs(" data-load=\"", f);
		bc_svg_escape(f, s->load);
		fputc('"', f);
	}
	if (s->axle) {
		fputs(" data-axle=\"", f);
		bc_svg_escape(f, s->axle);
		fputc('"', f);
	}
	if (!isnan(s->mu))
		fprintf(f, " data-mu=\"%.10g\"", s->mu);
	if (!isnan(s->z))
		fprintf(f, " data-z=\"%.10g\"", s->z);
	fputs(" data-points=\"", f);
	for (i = 0; i < s->n; i++)
		fprintf(f, "%s%.10g,%.10g", i ? " " : "", s->x[i], s->y[i]);
	fputc('"', f);
	if (strcmp(s->tag, "path") == 0) {
		/* a diamond marker around the point, M/L/Z only */
		double px = bc_axis_px(ax, s->x[0]), py = bc_axis_px(ay, s->y[0]);

		fprintf(f, " d=\"M %.2f %.2f L %.2f %.2f L %.2f %.2f L %.2f %.2f Z\"/>\n", px, py - 6, px + 6, py, px,
			py + 6, px - 6, py);
		return;
	}
	fputs(" points=\"", f);
	for (i = 0; i < s->n; i++)
		fprintf(f, "%s%.2f,%.2f", i ? " " : "", bc_axis_px(ax, s->x[i]), bc_axis_px(ay, s->y[i]));
	fputs("\" clip-path=\"url(#plot-clip)\"/>\n", f);
}
