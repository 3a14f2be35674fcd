#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "diag.h"

void bc_err_at(struct bc_err *e, const struct bc_pos *pos, const char *fmt, ...)
{
	va_list ap;
	int n = 0;

	if (pos && pos->origin && pos->line > 0)
		n = snprintf(e->msg, sizeof e->msg, "%s:%d:%d: ", pos->origin, pos->line, pos->col);
	else if (pos && pos->origin)
		n = snprintf(e->msg, sizeof e->msg, "%s: ", pos->origin);
	if (n < 0 || (size_t)n >= sizeof e->msg)
		n = 0;
	va_start(ap, fmt);
	vsnprintf(e->msg + n, sizeof e->msg - (size_t)n, fmt, ap);
	va_end(ap);
}

void bc_err_set(struct bc_err *e, const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	vsnprintf(e->msg, sizeof e->msg, fmt, ap);
	va_end(ap);
}

/* Optimal string alignment distance: a swap of two neighbours costs one. */
size_t bc_edit_distance(const char *a, const char *b)
{
	size_t la = strlen(a), lb = strlen(b), i, j;
	size_t d[64][64];

	if (la >= 63 || lb >= 63)
		return (size_t)-1;
	for (i = 0; i <= la; i++)
		d[i][0] = i;
	for (j = 0; j <= lb; j++)
		d[0][j] = j;
	for (i = 1; i <= la; i++)
		for (j = 1; j <= lb; j++) {
			size_t best = d[i - 1][j - 1] + (a[i - 1] != b[j - 1]);

			if (d[i - 1][j] + 1 < best)
				best = d[i - 1][j] + 1;
			if (d[i][j - 1] + 1 < best)
				best = d[i][j - 1] + 1;
			if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] &&
			    d[i - 2][j - 2] + 1 < best)
				best = d[i - 2][j - 2] + 1;
			d[i][j] = best;
		}
	return d[la][lb];
}

const char *bc_did_you_mean(const char *s, const char *const *names, size_t n)
{
	const char *best = NULL;
	size_t bestd = (size_t)-1, i, len = strlen(s);

	for (i = 0; i < n; i++) {
		size_t d = bc_edit_distance(s, names[i]);

		if (d < bestd) {
			bestd = d;
			best = names[i];
		}
	}
	/* Close enough: a third of the word, at least one edit, at most three. */
	if (best && bestd <= (len / 3 > 3 ? 3 : (len / 3 < 1 ? 1 : len / 3)))
		return best;
	if (best && len >= 4 && (strstr(best, s) || strstr(s, best)))
		return best;
	return NULL;
}
