/* One diagnostics module: errors are formatted into a buffer by the edges and
 * printed by the command line as `brakecalc: FILE:LINE:COL: message`. */
#ifndef BC_DIAG_H
#define BC_DIAG_H

#include <stddef.h>

/* Where a value came from: a file position (line, col from 1), or a
 * command-line option (line 0, origin is the option text). */
struct bc_pos {
	const char *origin;
	int line, col;
};

struct bc_err {
	char msg[1024];
};

#if defined(__GNUC__)
#define BC_PRINTF(a, b) __attribute__((format(printf, a, b)))
#else
#define BC_PRINTF(a, b)
#endif

/* Format "ORIGIN:LINE:COL: message" (or "ORIGIN: message" without a line). */
void bc_err_at(struct bc_err *e, const struct bc_pos *pos, const char *fmt, ...) BC_PRINTF(3, 4);
void bc_err_set(struct bc_err *e, const char *fmt, ...) BC_PRINTF(2, 3);
/* Edit distance for "did you mean" hints. */
size_t bc_edit_distance(const char *a, const char *b);
/* The closest of names[] to s when it is close enough, else NULL. */
const char *bc_did_you_mean(const char *s, const char *const *names, size_t n);

#endif
