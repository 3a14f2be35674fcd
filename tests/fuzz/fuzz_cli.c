/* libFuzzer target: every subcommand's option parser and computation, run in
 * process through bc_main with an argv built from the fuzz bytes:
 *   byte 0: subcommand, byte 1: vehicle file, byte 2: output format,
 *   the rest: arguments separated by newlines.
 * -o FILE writes only into a temporary folder of this process: FILE becomes
 * that folder's file with FILE's extension, removed after the run.
 * The exit status must be 0, 1 or 2 and no NaN or inf may be printed. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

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

static char tmp_dir[64];

static void remove_dir(void)
{
	rmdir(tmp_dir);
}

/* -o's value inside this process's temporary folder, keeping at most 8
 * characters of its extension; NULL when the folder cannot be made. */
static const char *out_path(const char *given)
{
	static char path[128];
	char *dir = tmp_dir;
	const char *dot = strrchr(given, '.');
	char ext[10] = "";
	size_t i, n = 0;

	if (!dir[0]) {
		snprintf(tmp_dir, sizeof tmp_dir, "/tmp/fuzz_cli.XXXXXX");
		if (!mkdtemp(dir)) {
			dir[0] = '\0';
			return NULL;
		}
		atexit(remove_dir);
	}
	if (dot && !strchr(dot, '/'))
		for (i = 0; dot[i] && n < sizeof ext - 1; i++)
			if (i == 0 || (dot[i] >= 'a' && dot[i] <= 'z') || (dot[i] >= 'A' && dot[i] <= 'Z'))
				ext[n++] = dot[i];
	ext[n] = '\0';
	snprintf(path, sizeof path, "%s/out%s", dir, ext);
	return path;
}

/* Is a an abbreviation of --output (--o, --ou, ... --output, =VALUE)? */
static int is_output(const char *a)
{
	size_t n = strcspn(a, "=");

	return n >= 3 && strncmp(a, "--output", n) == 0 && n <= 8;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	static const char *const subs[] = { "show", "stop", "ideal", "efficiency", "proportion", "booster",
					    "size", "help", "stpo", "retarder", "check", "diagram", "simulate",
					    "air", "bias", "thermal", "report" };
	static const char *const files[] = { "vehicles/gillespie-car.yaml", "vehicles/surrey-fwd-car.yaml",
					     "vehicles/mining-truck.yaml", "vehicles/gillespie-light-truck.yaml",
					     "tests/proportion/no-valve-passes.yaml", "vehicles/truck-6x4.yaml",
					     "vehicles/truck-4x2.yaml", "tests/cli/data/five-axle.yaml",
					     "vehicles/tractor-semitrailer-3s2.yaml", "vehicles/car-caravan.yaml",
					     "tests/cli/data/truck-drawbar.yaml", "vehicles/polito-fsae.yaml",
					     "tests/cli/data/mit-fsae.yaml", "tests/cli/data/thermal-pcbrake.yaml" };
	static const char *const fmts[] = { "table", "csv", "json", "auto", "html" };
	char *argv[72], *buf, *p, *outbuf = NULL, oarg[160];
	const char *opath = NULL;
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
	argv[argc++] = (char *)fmts[data[2] % 5];
	for (p = buf; argc < 70;) {
		char *nl = strchr(p, '\n');

		argv[argc++] = p;
		if (!nl)
			break;
		*nl = '\0';
		p = nl + 1;
	}
	argv[argc] = NULL;
	/* -o FILE and --output FILE (abbreviations, =FILE, -oFILE) write into the
	 * temporary folder only; other short clusters holding o are refused */
	for (rc = 5; rc < argc; rc++) {
		char *a = argv[rc];

		if (strcmp(a, "--") == 0)
			break;
		if (strcmp(a, "-o") == 0 || (is_output(a) && !strchr(a, '='))) {
			if (rc + 1 >= argc || !(opath = out_path(argv[rc + 1]))) {
				free(buf);
				return 0;
			}
			argv[++rc] = (char *)opath;
		} else if (strncmp(a, "-o", 2) == 0 || (is_output(a) && strchr(a, '='))) {
			const char *v = a[1] == 'o' ? a + 2 : strchr(a, '=') + 1;

			if (!(opath = out_path(v))) {
				free(buf);
				return 0;
			}
			snprintf(oarg, sizeof oarg, "--output=%s", opath);
			argv[rc] = oarg;
		} else if ((a[0] == '-' && a[1] != '-' && strchr(a, 'o'))) {
			free(buf);
			return 0;
		}
	}
	/* report runs stay short: no Monte Carlo parts unless --monte-carlo is
	 * given (and limited below) */
	if (strcmp(argv[1], "report") == 0) {
		int mc = 0;

		for (rc = 5; rc < argc; rc++)
			mc |= strncmp(argv[rc], "--mo", 4) == 0 || strncmp(argv[rc], "--no", 4) == 0;
		if (!mc && argc < 70)
			argv[argc++] = (char *)"--no-monte-carlo";
		argv[argc] = NULL;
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
	if (opath)
		unlink(opath);
	if (rc < 0 || rc > 2)
		abort();
	if (outbuf && bad_number(outbuf))
		abort();
	free(outbuf);
	free(buf);
	return 0;
}
