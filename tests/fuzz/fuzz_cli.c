/* libFuzzer target: every subcommand's option parser and computation, run in
 * process through bc_main with an argv built from the fuzz bytes:
 *   byte 0: subcommand, byte 1: vehicle file, byte 2: output format,
 *   the rest: arguments separated by newlines.
 * The exit status must be 0, 1 or 2 and no NaN or inf may be printed. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static int bad_number(const char *out)
{
	static const char *const pats[] = { ": nan", ": -nan", ": inf", ": -inf", ",nan", ",-nan", ",inf",
					    ",-inf", " nan", " -nan", " inf\n", " -inf", "nan,", "inf," };
	size_t i;

	for (i = 0; i < sizeof pats / sizeof pats[0]; i++)
		if (strstr(out, pats[i]))
			return 1;
	return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	static const char *const subs[] = { "show", "stop", "ideal", "efficiency", "proportion", "booster",
					    "size", "help", "stpo", "retarder", "check", "diagram", "simulate",
					    "air", "bias", "thermal" };
	static const char *const files[] = { "vehicles/gillespie-car.yaml", "vehicles/surrey-fwd-car.yaml",
					     "vehicles/mining-truck.yaml", "vehicles/gillespie-light-truck.yaml",
					     "tests/proportion/no-valve-passes.yaml", "vehicles/truck-6x4.yaml",
					     "vehicles/truck-4x2.yaml", "tests/cli/data/five-axle.yaml",
					     "vehicles/tractor-semitrailer-3s2.yaml", "vehicles/car-caravan.yaml",
					     "tests/cli/data/truck-drawbar.yaml", "vehicles/polito-fsae.yaml",
					     "tests/cli/data/mit-fsae.yaml", "tests/cli/data/thermal-pcbrake.yaml" };
	static const char *const fmts[] = { "table", "csv", "json" };
	char *argv[72], *buf, *p, *outbuf = NULL;
	size_t outlen = 0;
	int argc = 0, rc;
	FILE *out, *err;

	if (size < 3 || size > 2048)
		return 0;
	buf = malloc(size - 2);
	if (!buf)
		return 0;
	memcpy(buf, data + 3, size - 3);
	buf[size - 3] = '\0';
	argv[argc++] = (char *)"brakecalc";
	argv[argc++] = (char *)subs[data[0] % (sizeof subs / sizeof subs[0])];
	argv[argc++] = (char *)files[data[1] % (sizeof files / sizeof files[0])];
	argv[argc++] = (char *)"-f";
	argv[argc++] = (char *)fmts[data[2] % 3];
	for (p = buf; argc < 70;) {
		char *nl = strchr(p, '\n');

		argv[argc++] = p;
		if (!nl)
			break;
		*nl = '\0';
		p = nl + 1;
	}
	argv[argc] = NULL;
	/* never let the fuzzer write files: no -o / --output (nor -ho and the
	 * like, nor abbreviations of --output) */
	for (rc = 5; rc < argc; rc++)
		if ((argv[rc][0] == '-' && argv[rc][1] != '-' && strchr(argv[rc], 'o')) ||
		    strncmp(argv[rc], "--o", 3) == 0) {
			free(buf);
			return 0;
		}
	/* simulate runs stay short: its own --dt, --t-end and --every (and their
	 * abbreviations) are tested by the CLI suite, not here */
	if (strcmp(argv[1], "simulate") == 0)
		for (rc = 5; rc < argc; rc++)
			if (strncmp(argv[rc], "--d", 3) == 0 || strncmp(argv[rc], "--t", 3) == 0 ||
			    strncmp(argv[rc], "--ev", 4) == 0) {
				free(buf);
				return 0;
			}
	/* thermal runs stay short: at most 20 stops, and its --every, --time,
	 * --distance and --t-end (and their abbreviations) are the CLI suite's */
	if (strcmp(argv[1], "thermal") == 0)
		for (rc = 5; rc < argc; rc++)
			if (strncmp(argv[rc], "--ev", 4) == 0 || strncmp(argv[rc], "--ti", 4) == 0 ||
			    strncmp(argv[rc], "--di", 4) == 0 || strncmp(argv[rc], "--t-", 4) == 0 ||
			    (strncmp(argv[rc], "--st", 4) == 0 &&
			     strtod(strchr(argv[rc], '=') ? strchr(argv[rc], '=') + 1 : rc + 1 < argc ? argv[rc + 1] : "0",
				    NULL) > 20) ||
			    (strncmp(argv[rc], "--in", 4) == 0 &&
			     !(strtod(strchr(argv[rc], '=') ? strchr(argv[rc], '=') + 1 : rc + 1 < argc ? argv[rc + 1] : "0",
				      NULL) < 1e4))) {
				free(buf);
				return 0;
			}
	/* Monte Carlo runs stay small: at most 3000 samples and 4 threads
	 * (--monte-carlo, --jobs, -j and their abbreviations, VALUE or =VALUE) */
	for (rc = 5; rc < argc; rc++) {
		const char *a = argv[rc], *val = NULL, *eq = strchr(a, '=');
		unsigned long long lim = 0;

		if (strncmp(a, "--mo", 4) == 0)
			lim = 3000;
		else if (strncmp(a, "--jo", 4) == 0 || (a[0] == '-' && a[1] != '-' && strchr(a, 'j')))
			lim = 4;
		if (!lim)
			continue;
		if (a[0] == '-' && a[1] != '-' && strchr(a, 'j') && strchr(a, 'j')[1])
			val = strchr(a, 'j') + 1; /* -j8 */
		else
			val = eq ? eq + 1 : rc + 1 < argc ? argv[rc + 1] : "0";
		if (strtoull(val, NULL, 10) > lim || strchr(val, '-')) {
			free(buf);
			return 0;
		}
	}
	out = open_memstream(&outbuf, &outlen);
	err = fopen("/dev/null", "w");
	if (!out || !err)
		abort();
	rc = bc_main(argc, argv, out, err);
	fclose(out);
	fclose(err);
	if (rc < 0 || rc > 2)
		abort();
	if (outbuf && bad_number(outbuf))
		abort();
	free(outbuf);
	free(buf);
	return 0;
}
