/* Monte Carlo engine: blocks of samples handed to threads, order-free sums,
 * and exact order statistics in bounded memory (SPEC 4.11).
 *
 * Means: every value is added as a 60-bit fixed-point integer into a 128-bit
 * sum, so sums are exact and associative: any split over threads gives the
 * same bits. Percentiles: a pilot over the first PILOT samples estimates each
 * wanted rank; the main pass counts the values below a window around the
 * estimate (five standard errors of the pilot's rank each side) and keeps
 * those inside, and when the exact rank falls inside the window it is
 * selected there: one pass. Otherwise (a rare miss, ties that overfill the
 * window, runs of tens of millions where the window would be too large) the
 * exact fallback runs: pass 1 histograms every sample over the pilot's
 * range, each rank then lies in one bin, and pass 2 (regenerating the samples
 * from their counters) keeps only the values in that bin and selects the rank
 * among them. A bin holding more than CAP values is histogrammed again
 * instead, one level deeper, until it is small enough or holds one value. */
#include <inttypes.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "bc_core.h"
#include "mc.h"

__extension__ typedef __int128 i128;

/* 2^56: |x| < 64 converts to an int64 exactly for |x| >= 1/16, to 2^-56 below */
#define FIX_SCALE 0x1p56
#define FIX_MAX 64.0
#define BLOCK 1024
#define BINS 4096
#define CAP (1u << 17)
#define MAX_LEVELS 12
#define PILOT 131072
#define WCAP (1u << 18)   /* window values kept per target and thread */

enum pass_kind { P_PILOT, P_MAIN, P_REFINE };

struct level {
	struct bc_hist_range r;
	int bin;
};

struct target {
	size_t q;
	uint64_t rank;            /* 1-based, among the members of the current bin */
	uint64_t count;           /* members of the current bin */
	int nlev;
	struct level lev[MAX_LEVELS];
	double lo_e, hi_e;        /* edges of the current bin */
	bool done, collect;
	double value;
	struct bc_hist_range sub; /* the next level, when not collecting */
	double *buf;
	_Atomic uint64_t nbuf;
	bool window;              /* the main pass keeps [wlo, whi] */
	double wlo, whi;
};

struct shared {
	struct bc_mc_run *r;
	enum pass_kind kind;
	uint64_t lo, hi;
	_Atomic uint64_t next_block, done_samples;
	_Atomic int stop, finished;
	int hq[BC_MC_MAX_Q];      /* histogram slot of a quantity, or -1 */
	size_t nhq;
	struct bc_hist_range qr[BC_MC_MAX_Q];
	struct target *t;
	size_t nt;
	bool do_hist, do_window;  /* what the main pass does besides the sums */
	double *pilot;            /* nhq x PILOT values of the pilot's samples */
};

struct worker {
	struct shared *sh;
	pthread_t tid;
	void *scratch;
	double q[BC_MC_MAX_Q];
	i128 sum[BC_MC_MAX_Q];
	uint64_t valid[BC_MC_MAX_Q];
	double mn[BC_MC_MAX_Q], mx[BC_MC_MAX_Q];
	uint64_t *hist;           /* nhq x BINS in the main pass, nt x BINS in a refinement */
	double tmin[BC_MC_MAX_TARGETS], tmax[BC_MC_MAX_TARGETS];
	uint64_t wbelow[BC_MC_MAX_TARGETS];
	double *wbuf[BC_MC_MAX_TARGETS];
	size_t wn[BC_MC_MAX_TARGETS], wcap[BC_MC_MAX_TARGETS];
	bool wfull[BC_MC_MAX_TARGETS];
	bool failed, overflow;
};

static bool member(const struct target *t, double x)
{
	int l;

	for (l = 0; l < t->nlev; l++)
		if (bc_hist_bin(&t->lev[l].r, x) != t->lev[l].bin)
			return false;
	return true;
}

/* Keep x in the worker's window buffer of target k. */
static void keep(struct worker *w, size_t k, double x)
{
	if (w->wn[k] == w->wcap[k]) {
		size_t cap = w->wcap[k] ? 2 * w->wcap[k] : 1024;
		double *nb = cap <= WCAP ? realloc(w->wbuf[k], cap * sizeof *nb) : NULL;

		if (!nb) {
			w->wfull[k] = true;
			return;
		}
		w->wbuf[k] = nb;
		w->wcap[k] = cap;
	}
	w->wbuf[k][w->wn[k]++] = x;
}

static void one_sample(struct worker *w, const struct shared *sh, uint64_t i)
{
	const struct bc_mc_run *r = sh->r;
	size_t k;

	switch (sh->kind) {
	case P_PILOT:
		for (k = 0; k < r->nq; k++)
			if (sh->hq[k] >= 0)
				sh->pilot[(size_t)sh->hq[k] * PILOT + i] = w->q[k];
		break;
	case P_MAIN:
		for (k = 0; k < r->nq; k++) {
			double x = w->q[k];

			if (isnan(x))
				continue;
			if (!(fabs(x) < FIX_MAX)) {
				w->overflow = true;
				continue;
			}
			w->valid[k]++;
			w->sum[k] += (int64_t)(x * FIX_SCALE);
			if (sh->hq[k] >= 0) { /* the range matters for percentiles only */
				w->mn[k] = x < w->mn[k] ? x : w->mn[k];
				w->mx[k] = x > w->mx[k] ? x : w->mx[k];
			}
			if (sh->do_hist && sh->hq[k] >= 0)
				w->hist[(size_t)sh->hq[k] * BINS + (size_t)bc_hist_bin(&sh->qr[sh->hq[k]], x)]++;
		}
		for (k = 0; sh->do_window && k < sh->nt; k++) {
			const struct target *t = &sh->t[k];
			double x = w->q[t->q];

			if (!t->window || isnan(x))
				continue;
			if (x < t->wlo)
				w->wbelow[k]++;
			else if (x <= t->whi && !w->wfull[k])
				keep(w, k, x);
		}
		break;
	case P_REFINE:
		for (k = 0; k < sh->nt; k++) {
			struct target *t = &sh->t[k];
			double x = w->q[t->q];

			if (t->done || isnan(x) || !member(t, x))
				continue;
			w->tmin[k] = x < w->tmin[k] ? x : w->tmin[k];
			w->tmax[k] = x > w->tmax[k] ? x : w->tmax[k];
			if (t->collect) {
				uint64_t at = atomic_fetch_add(&t->nbuf, 1);

				if (at < t->count)
					t->buf[at] = x;
			} else {
				w->hist[k * BINS + (size_t)bc_hist_bin(&t->sub, x)]++;
			}
		}
		break;
	}
}

static void *work(void *arg)
{
	struct worker *w = arg;
	struct shared *sh = w->sh;
	const struct bc_mc_run *r = sh->r;

	for (;;) {
		uint64_t b = atomic_fetch_add(&sh->next_block, 1), s0, s1, i;

		if (b >= (sh->hi - sh->lo + BLOCK - 1) / BLOCK || atomic_load(&sh->stop))
			break;
		s0 = sh->lo + b * BLOCK;
		s1 = s0 + BLOCK < sh->hi ? s0 + BLOCK : sh->hi;
		for (i = s0; i < s1; i++) {
			if (r->eval(r->ctx, w->scratch, i, w->q)) {
				w->failed = true;
				atomic_store(&sh->stop, 1);
				break;
			}
			one_sample(w, sh, i);
		}
		atomic_fetch_add(&sh->done_samples, s1 - s0);
	}
	atomic_fetch_add(&sh->finished, 1);
	return NULL;
}

static double now_s(void)
{
	struct timespec ts;

	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static void reset_worker(struct worker *w, size_t nq, size_t hist_len)
{
	size_t k;

	for (k = 0; k < nq; k++) {
		w->sum[k] = 0;
		w->valid[k] = 0;
		w->mn[k] = BC_INF;
		w->mx[k] = -BC_INF;
	}
	for (k = 0; k < BC_MC_MAX_TARGETS; k++) {
		w->tmin[k] = BC_INF;
		w->tmax[k] = -BC_INF;
		w->wbelow[k] = 0;
		w->wn[k] = 0;
		w->wfull[k] = false;
	}
	if (w->hist)
		memset(w->hist, 0, hist_len * sizeof w->hist[0]);
	w->failed = w->overflow = false;
}

/* One pass over samples [lo, hi) on every thread; -1 when a sample failed. */
static int run_pass(struct shared *sh, struct worker *ws, int nw, enum pass_kind kind, uint64_t lo, uint64_t hi,
		    size_t hist_len, double t0, int pass_no)
{
	struct bc_mc_run *r = sh->r;
	/* with progress lines every worker is a thread and this one watches */
	int first = r->progress && hi - lo > 1000000 ? 0 : 1, i, started;
	bool printed = false;

	sh->kind = kind;
	sh->lo = lo;
	sh->hi = hi;
	atomic_store(&sh->next_block, 0);
	atomic_store(&sh->done_samples, 0);
	atomic_store(&sh->stop, 0);
	atomic_store(&sh->finished, 0);
	for (i = 0; i < nw; i++)
		reset_worker(&ws[i], r->nq, hist_len);
	started = first;
	while (started < nw && pthread_create(&ws[started].tid, NULL, work, &ws[started]) == 0)
		started++;
	for (i = started; i < nw; i++)
		work(&ws[i]); /* a thread that could not start: its worker runs here */
	if (first == 0) {
		while (atomic_load(&sh->finished) < nw) {
			struct timespec ts = { 0, 100000000 };

			nanosleep(&ts, NULL);
			if (now_s() - t0 > 1.0) {
				fprintf(r->progress, "\rbrakecalc: Monte Carlo pass %d: %5.1f %%", pass_no,
					100.0 * (double)atomic_load(&sh->done_samples) / (double)(hi - lo));
				fflush(r->progress);
				printed = true;
			}
		}
	} else {
		work(&ws[0]);
	}
	for (i = first; i < started; i++)
		pthread_join(ws[i].tid, NULL);
	if (printed) {
		fprintf(r->progress, "\r%60s\r", "");
		fflush(r->progress);
	}
	for (i = 0; i < nw; i++)
		if (ws[i].failed)
			return -1;
	return 0;
}

/* The first sample that cannot be evaluated, found again in order. */
static uint64_t first_failure(const struct bc_mc_run *r, struct worker *w)
{
	uint64_t i;

	for (i = 0; i < r->n; i++)
		if (r->eval(r->ctx, w->scratch, i, w->q))
			return i;
	return r->n;
}

/* Edges of bin b of range rr, clipped to [mn, mx]. */
static void bin_edges(const struct bc_hist_range *rr, int b, double mn, double mx, double *lo, double *hi)
{
	*lo = b == 0 || !(rr->inv_width > 0) ? mn : fmax(mn, rr->lo + b / rr->inv_width);
	*hi = b == rr->nbins - 1 || !(rr->inv_width > 0) ? mx : fmin(mx, rr->lo + (b + 1) / rr->inv_width);
}

/* Descend into the bin of h holding the target's rank. */
static void descend(struct target *t, const struct bc_hist_range *rr, const uint64_t *h, double mn, double mx)
{
	uint64_t cum = 0;
	int b;

	for (b = 0; b < rr->nbins - 1 && cum + h[b] < t->rank; b++)
		cum += h[b];
	t->lev[t->nlev].r = *rr;
	t->lev[t->nlev].bin = b;
	t->nlev++;
	t->rank -= cum;
	t->count = h[b];
	bin_edges(rr, b, mn, mx, &t->lo_e, &t->hi_e);
}

/* Collect or histogram the current bin in the next pass. */
static int plan(struct target *t)
{
	t->collect = t->count <= CAP || t->nlev >= MAX_LEVELS || !(t->hi_e > t->lo_e);
	atomic_store(&t->nbuf, 0);
	if (t->collect) {
		t->buf = malloc((size_t)t->count * sizeof t->buf[0]);
		return t->buf ? 0 : -1;
	}
	bc_hist_range_set(&t->sub, t->lo_e, t->hi_e, BINS);
	return 0;
}

int bc_mc_default_threads(void)
{
	long n = sysconf(_SC_NPROCESSORS_ONLN);

	return n < 1 ? 1 : n > 256 ? 256 : (int)n;
}

static double fixed_mean(i128 sum, uint64_t n)
{
	/* n equal values give that value back (an exact quotient); otherwise one
	 * rounding of the sum and one of the division: a count's mean is the
	 * correctly rounded count / n */
	if (sum % (i128)n == 0)
		return (double)(sum / (i128)n) / FIX_SCALE;
	return (double)sum / (double)n / FIX_SCALE;
}

/* Pilot over the first samples: each quantity's range (for the fallback's
 * histograms) and a window around each wanted rank. */
static int pilot_windows(struct shared *sh, struct worker *ws, int nw, size_t hist_len, double t0)
{
	const struct bc_mc_run *r = sh->r;
	uint64_t np = r->n < PILOT ? r->n : PILOT;
	size_t h, j, i, m[BC_MC_MAX_Q];

	sh->pilot = malloc(sh->nhq * PILOT * sizeof *sh->pilot);
	if (!sh->pilot)
		return 0; /* no windows: the exact fallback needs no pilot memory */
	if (run_pass(sh, ws, nw, P_PILOT, 0, np, hist_len, t0, 0))
		return -1;
	for (h = 0; h < sh->nhq; h++) {
		double *s = sh->pilot + h * PILOT;

		double lo = BC_INF, hi = -BC_INF;

		for (i = 0, m[h] = 0; i < np; i++)
			if (!isnan(s[i])) {
				lo = s[i] < lo ? s[i] : lo;
				hi = s[i] > hi ? s[i] : hi;
				s[m[h]++] = s[i];
			}
		if (m[h])
			bc_hist_range_set(&sh->qr[h], lo, hi, BINS);
	}
	for (j = 0; j < r->ntargets; j++) {
		struct target *t = &sh->t[j];
		size_t hq = (size_t)sh->hq[r->target_q[j]], mm = m[hq];
		double *s = sh->pilot + hq * PILOT;
		double p = r->target_p[j], d;

		t->window = false;
		if (mm == 0)
			continue;
		/* five standard errors of the pilot's rank, and three ranks */
		d = 5 * sqrt(p * (1 - p) / (double)mm) + 3.0 / (double)mm;
		if (2 * d * (double)r->n > 0.5 * WCAP * nw)
			continue; /* the window would hold too much: the exact fallback */
		t->window = true;
		/* the window's ends are two order statistics of the pilot: selected
		 * (O(n) each), not read off a sorted copy (qsort was most of a
		 * 100,000-sample run) */
		t->wlo = p - d <= 0 ? -BC_INF : bc_select_kth(s, mm, (size_t)floor((p - d) * (double)mm));
		t->whi = p + d >= 1 ? BC_INF
				    : bc_select_kth(s, mm, (size_t)fmin(ceil((p + d) * (double)mm), (double)(mm - 1)));
		sh->do_window = true;
	}
	free(sh->pilot);
	sh->pilot = NULL;
	return 0;
}

/* The rank inside the window: 0 with t->value, -1 when it lies outside. */
static int window_select(struct target *t, size_t j, struct worker *ws, int nw)
{
	uint64_t below = 0, inside = 0;
	double *all;
	int i;

	for (i = 0; i < nw; i++) {
		if (ws[i].wfull[j])
			return -1;
		below += ws[i].wbelow[j];
		inside += ws[i].wn[j];
	}
	if (!(t->rank > below && t->rank <= below + inside))
		return -1;
	all = malloc((size_t)inside * sizeof *all);
	if (!all)
		return -1;
	for (i = 0, inside = 0; i < nw; i++) {
		if (ws[i].wn[j])
			memcpy(all + inside, ws[i].wbuf[j], ws[i].wn[j] * sizeof *all);
		inside += ws[i].wn[j];
	}
	t->value = bc_select_kth(all, (size_t)inside, (size_t)(t->rank - below - 1));
	free(all);
	return 0;
}

int bc_mc_execute(struct bc_mc_run *r, struct bc_err *e)
{
	struct shared *sh = calloc(1, sizeof *sh);
	struct target *tg = r->ntargets ? calloc(r->ntargets, sizeof *tg) : NULL;
	struct worker *ws;
	int nw = r->threads < 1 ? 1 : r->threads, i, rc = -1, pass = 0;
	size_t k, j, hist_len;
	double t0 = now_s(), mn[BC_MC_MAX_Q], mx[BC_MC_MAX_Q];
	bool pct = r->percentiles && r->ntargets > 0;

	ws = calloc((size_t)nw, sizeof *ws);
	if (!sh || !ws || (r->ntargets && !tg) || r->nq > BC_MC_MAX_Q || r->ntargets > BC_MC_MAX_TARGETS) {
		bc_err_set(e, "Monte Carlo: out of memory");
		goto out;
	}
	sh->r = r;
	sh->t = tg;
	sh->nt = pct ? r->ntargets : 0;
	for (k = 0; k < r->nq; k++)
		sh->hq[k] = -1;
	for (j = 0; pct && j < r->ntargets; j++) {
		tg[j].q = r->target_q[j];
		if (sh->hq[r->target_q[j]] < 0)
			sh->hq[r->target_q[j]] = (int)sh->nhq++;
	}
	hist_len = (sh->nhq > sh->nt ? sh->nhq : sh->nt) * BINS;
	for (i = 0; i < nw; i++) {
		ws[i].sh = sh;
		ws[i].scratch = calloc(1, r->scratch_size ? r->scratch_size : 1);
		ws[i].hist = hist_len ? malloc(hist_len * sizeof ws[i].hist[0]) : NULL;
		if (!ws[i].scratch || (hist_len && !ws[i].hist)) {
			bc_err_set(e, "Monte Carlo: out of memory");
			goto out;
		}
	}
	if (pct && pilot_windows(sh, ws, nw, hist_len, t0))
		goto failed;
	if (run_pass(sh, ws, nw, P_MAIN, 0, r->n, hist_len, t0, ++pass))
		goto failed;
	for (k = 0; k < r->nq; k++) {
		i128 sum = 0;

		r->valid[k] = 0;
		mn[k] = BC_INF;
		mx[k] = -BC_INF;
		for (i = 0; i < nw; i++) {
			sum += ws[i].sum[k];
			r->valid[k] += ws[i].valid[k];
			mn[k] = fmin(mn[k], ws[i].mn[k]);
			mx[k] = fmax(mx[k], ws[i].mx[k]);
			if (ws[i].overflow) {
				bc_err_set(e, "Monte Carlo: a quantity left (-%g, %g)", FIX_MAX, FIX_MAX);
				goto out;
			}
		}
		r->mean[k] = r->valid[k] ? fixed_mean(sum, r->valid[k]) : BC_NAN;
	}
	for (j = 0; j < r->ntargets; j++)
		r->pct[j] = BC_NAN;
	if (pct) {
		bool active = false, fallback = false;

		for (j = 0; j < r->ntargets; j++) {
			struct target *t = &tg[j];
			uint64_t v = r->valid[r->target_q[j]];
			uint64_t per = (uint64_t)llround(r->target_p[j] * 100);

			t->q = r->target_q[j];
			t->done = true;
			t->value = BC_NAN;
			if (v == 0)
				continue;
			if (!(mx[t->q] > mn[t->q])) {
				t->value = mn[t->q];
				continue;
			}
			/* nearest rank: the ceil(p N)-th smallest, p in whole percent */
			t->rank = (per * v + 99) / 100;
			if (t->rank < 1)
				t->rank = 1;
			if (t->window && window_select(t, j, ws, nw) == 0)
				continue;
			t->done = false;
			fallback = true;
		}
		if (fallback) {
			/* the exact path: histogram every sample, then refine */
			sh->do_window = false;
			sh->do_hist = true;
			if (run_pass(sh, ws, nw, P_MAIN, 0, r->n, hist_len, t0, ++pass))
				goto failed;
			for (k = 0; k < sh->nhq * BINS; k++)
				for (i = 1; i < nw; i++)
					ws[0].hist[k] += ws[i].hist[k];
			for (j = 0; j < r->ntargets; j++) {
				struct target *t = &tg[j];
				size_t hq = (size_t)sh->hq[t->q];

				if (t->done)
					continue;
				descend(t, &sh->qr[hq], ws[0].hist + hq * BINS, mn[t->q], mx[t->q]);
				active = true;
			}
		}
		while (active) {
			for (j = 0; j < r->ntargets; j++)
				if (!tg[j].done && plan(&tg[j])) {
					bc_err_set(e, "Monte Carlo: out of memory");
					goto out;
				}
			if (run_pass(sh, ws, nw, P_REFINE, 0, r->n, hist_len, t0, ++pass))
				goto failed;
			active = false;
			for (j = 0; j < r->ntargets; j++) {
				struct target *t = &tg[j];
				double lo = BC_INF, hi = -BC_INF;

				if (t->done)
					continue;
				for (i = 0; i < nw; i++) {
					lo = fmin(lo, ws[i].tmin[j]);
					hi = fmax(hi, ws[i].tmax[j]);
				}
				if (t->collect) {
					t->value = bc_select_kth(t->buf, (size_t)t->count, (size_t)(t->rank - 1));
					free(t->buf);
					t->buf = NULL;
					t->done = true;
				} else if (!(hi > lo)) {
					t->value = lo; /* every member is one value */
					t->done = true;
				} else {
					uint64_t *h = ws[0].hist + j * BINS;

					for (i = 1; i < nw; i++)
						for (k = 0; k < BINS; k++)
							h[k] += ws[i].hist[j * BINS + k];
					descend(t, &t->sub, h, lo, hi);
					active = true;
				}
			}
		}
		for (j = 0; j < r->ntargets; j++)
			r->pct[j] = tg[j].value;
	}
	r->passes = pass;
	r->seconds = now_s() - t0;
	rc = 0;
	goto out;
failed:
	bc_err_set(e, "Monte Carlo sample %" PRIu64 " cannot be evaluated: the drawn vehicle is impossible "
		   "(a front load above the weight, a self-locking shoe, ...); narrow the tolerances",
		   first_failure(r, &ws[0]));
out:
	for (j = 0; tg && j < r->ntargets; j++)
		free(tg[j].buf);
	for (i = 0; ws && i < nw; i++) {
		free(ws[i].scratch);
		free(ws[i].hist);
		for (j = 0; j < BC_MC_MAX_TARGETS; j++)
			free(ws[i].wbuf[j]);
	}
	if (sh)
		free(sh->pilot);
	free(ws);
	free(tg);
	free(sh);
	return rc;
}
