/* The dispatcher: git-style table of subcommands; --help is generated from it. */
#include <errno.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

struct bc_cmd {
	const char *name;
	int (*run)(struct bc_cli *c, int argc, char **argv);
	const char *summary;
	const char *usage;
	const struct bc_optset *opts;
};

static const struct bc_cmd commands[] = {
	{ "show", cmd_show, "print the resolved vehicle (every derived value)",
	  "brakecalc show VEHICLE.yaml [--load NAME] [--set KEY=VALUE]...\n", &bc_show_optset },
	{ "stop", cmd_stop, "stopping distance, time, energy and power",
	  "brakecalc stop VEHICLE.yaml --speed V\n"
	  "       (--decel D | --force F | --pressure P | --pedal-force F | --mu MU)\n"
	  "       [--final-speed V] [--grade G] [--no-aero] [--no-rolling]\n"
	  "       [--clearance-time T] [--rise-time T]\n"
	  "       [--emergency | --circuit-failure front|rear] [--wet-road]\n"
	  "       [--pedal-force-limit F] [--allow-over-limit] [--gear N]\n", &bc_stop_optset },
	{ "ideal", cmd_ideal, "ideal front/rear distribution, lockup lines, critical deceleration",
	  "brakecalc ideal VEHICLE.yaml [--z-max Z] [--z-step Z] [--mu LIST] [--all-loads] [--wet-road]\n"
	  "       [--speed V]\n",
	  &bc_ideal_optset },
	{ "efficiency", cmd_efficiency, "braking efficiency vs application pressure or friction",
	  "brakecalc efficiency VEHICLE.yaml [--pressure-max P] [--pressure-step P] [--speed V]\n"
	  "brakecalc efficiency VEHICLE.yaml --vs-mu [--mu-max MU] [--mu-step MU] [--speed V] [--gear N]\n"
	  "       [--wet-road]\n"
	  "brakecalc efficiency VEHICLE.yaml --vs-mu --monte-carlo N [--seed S] [-j|--jobs N]\n"
	  "       [--no-percentiles] [--tolerance PATH=sigma:X|range:X]...\n"
	  "brakecalc efficiency VEHICLE.yaml --lockup-risk --monte-carlo N --road-mu MU|uniform:LO,HI|normal:M,S\n"
	  "       [--demand Z1:P1,Z2:P2|lognormal:MEDIAN,SIGMA] [--seed S] [-j N] [--tolerance ...]\n"
	  "       [--applications-per-mile N] [--miles-per-year N]\n",
	  &bc_efficiency_optset },
	{ "proportion", cmd_proportion, "proportioning valve against performance triangles, fitted with NLopt",
	  "brakecalc proportion VEHICLE.yaml [--knee P --slope S | --straight] [--requirements NAME|FILE]\n"
	  "brakecalc proportion VEHICLE.yaml --optimize [--front-first] [--pressure-max P]\n"
	  "       [--also-gain-ratio [--gain-ratio-range LO,HI]] [--requirements NAME|FILE]\n"
	  "       [--wet-road]\n"
	  "       [--monte-carlo N [--seed S] [-j|--jobs N] [--no-percentiles] [--tolerance PATH=SPEC]...]\n",
	  &bc_proportion_optset },
	{ "booster", cmd_booster, "boost ratio, saturation, pedal force / pressure / travel vs deceleration",
	  "brakecalc booster VEHICLE.yaml [--target-decel D --pedal-force F]\n"
	  "       [--pedal-force-max F] [--pedal-force-step F]\n", &bc_booster_optset },
	{ "size", cmd_size, "rear caliper piston for a front share; master cylinder for booster failure",
	  "brakecalc size VEHICLE.yaml (--front-share PHI | --ideal-at Z) [--axle NAME] [--standard-sizes LIST]\n"
	  "brakecalc size VEHICLE.yaml --booster-failure [--pedal-force-limit F] [--mu MU]\n"
	  "brakecalc size VEHICLE.yaml --balance-bar (--front-share PHI | --ideal-at Z [--speed V])\n"
	  "       [--bar-share S] [--standard-sizes LIST] [--target-decel D --pedal-force F]\n", &bc_size_optset },
	{ "check", cmd_check, "does the design comply with a standard (ECE R13-H, FMVSS 135/105, MSHA)",
	  "brakecalc check VEHICLE.yaml [--standard NAME] [--mu MU] [--speed V] [--grade G]\n"
	  "       [--pedal-force F] [--wet-road]\n"
	  "brakecalc check VEHICLE.yaml --standard ece-r13-type1 --hot-stop V [--hot-pressure P | --hot-pedal-force F]\n"
	  "       [--category M1..N3] [--max-speed V] [--allow-over-limit]\n"
	  "brakecalc check --list\n", &bc_check_optset },
	{ "diagram", cmd_diagram, "SVG brake-force, adhesion-utilisation and efficiency diagrams",
	  "brakecalc diagram VEHICLE.yaml [--kind force|adhesion|efficiency|coefficient] [-o|--output FILE.svg]\n"
	  "       [--mu LIST] [--requirements NAME|FILE] [--category M1|N1] [--wet-road]\n", &bc_diagram_optset },
	{ "simulate", cmd_simulate, "time-domain stop: tyre slip, wheel dynamics, EBD and ABS",
	  "brakecalc simulate VEHICLE.yaml --speed V --pedal step:F@T|ramp:F@T0-T1|FILE.csv [--mu MU]\n"
	  "brakecalc simulate VEHICLE.yaml --speed V --pressure step:P@T|ramp:P@T0-T1|FILE.csv\n"
	  "       [--abs] [--ebd] [--relaxation-length L] [--dt T] [--t-end T] [--final-speed V]\n"
	  "       [--every T] [--grade G] [--wet-road] [--circuit-failure front|rear]\n"
	  "       [--pedal-force-limit F] [--gear N]\n", &bc_simulate_optset },
	{ "retarder", cmd_retarder, "retarding force, power and the downhill grade a retarder holds",
	  "brakecalc retarder VEHICLE.yaml [--speed V] [--decel A | --force F | --power P]\n"
	  "       [--grade G] [--no-rolling]\n", &bc_retarder_optset },
	{ "bias", cmd_bias, "dynamic brake bias with downforce and drag; the balance-bar setting that meets it",
	  "brakecalc bias VEHICLE.yaml [--mu LIST] [--speed V | --speed-max V --speed-step V]\n"
	  "       [--gear N] [--match-speed V --match-mu MU]\n", &bc_bias_optset },
	{ "air", cmd_air, "air reserve over repeated full applications, FMVSS 121 reservoir ratio",
	  "brakecalc air VEHICLE.yaml [--pressure P] [--applications N]\n", &bc_air_optset },
	{ "thermal", cmd_thermal, "brake temperatures: a stop, a fade test, a cycle or a descent, and fade's cost",
	  "brakecalc thermal VEHICLE.yaml --speed V (--decel D | --force F | --pressure P | --pedal-force F)\n"
	  "       [--final-speed V] [--stops N --interval T [--hold] [--cooling-speed V]] [--t-end T]\n"
	  "brakecalc thermal VEHICLE.yaml --cycle FILE.csv [--hold] [--cooling-speed V]\n"
	  "brakecalc thermal VEHICLE.yaml --descent --speed V --grade G (--distance X | --time T) [--no-retarder]\n"
	  "brakecalc thermal VEHICLE.yaml --preset ece-r13-type1|ece-r13-type2|ece-r13-type2a\n"
	  "       [--category M1..N3] [--max-speed V]\n"
	  "       [--hot-stop V [--hot-pressure P | --hot-pedal-force F]] [--ambient T] [--initial-temperature T]\n"
	  "       [--slip S] [--no-fade] [--no-aero] [--no-rolling] [--gear N] [--clearance-time T]\n"
	  "       [--rise-time T] [--every T] [--allow-over-limit]\n", &bc_thermal_optset },
	{ "report", cmd_report, "the design-review document: every part in one self-contained HTML file",
	  "brakecalc report VEHICLE.yaml [-o FILE.html|FILE.json] [-f html|json] [--standard LIST]\n"
	  "       [--speeds LIST] [--mu LIST] [--monte-carlo N [--seed S] [-j|--jobs N] | --no-monte-carlo]\n",
	  &bc_report_optset },
};

#define NCOMMANDS (sizeof commands / sizeof commands[0])

static const char global_usage[] =
	"global options (before or after the subcommand):\n"
	"  -f, --format auto|table|csv|json\n"
	"                                output format (default auto: the table on a terminal, CSV otherwise)\n"
	"  -u, --units si|us             units of table and CSV output and of default grids (default si)\n"
	"      --table NAME              CSV's table (and -f table's one table): a dotted key path, or summary\n"
	"  -o, --output FILE             write FILE (atomically; its extension .csv, .json, .txt or .table\n"
	"                                names the format unless -f is given; diagram: .svg; - is stdout)\n"
	"      --load NAME               load condition (default: the first in the file)\n"
	"      --set KEY=VALUE           override a vehicle-file value by its dotted path\n"
	"  -h, --help                    this help; brakecalc help SUBCOMMAND\n"
	"      --version                 print the version\n"
	"exit status: 0 success, 1 a checked requirement is not met, 2 usage or input error\n";

static void usage_all(FILE *f)
{
	size_t i;

	fputs("usage: brakecalc [GLOBAL] SUBCOMMAND VEHICLE.yaml [OPTIONS]\n\nsubcommands:\n", f);
	for (i = 0; i < NCOMMANDS; i++)
		fprintf(f, "  %-12s %s\n", commands[i].name, commands[i].summary);
	fputs("  help         help on a subcommand\n", f);
	fputs("  completion   print the bash completion script (brakecalc completion bash)\n\n", f);
	fputs(global_usage, f);
	fputs("\nsee brakecalc(1) and brakecalc-vehicle(5)\n", f);
}

static void usage_cmd(FILE *f, const struct bc_cmd *cmd)
{
	fprintf(f, "brakecalc %s: %s\nusage: %s\n%s\nsee brakecalc(1)\n", cmd->name, cmd->summary,
		cmd->usage, global_usage);
}

/* Words of one option table for the completion script. */
static void put_opts(FILE *f, const struct bc_optset *o)
{
	size_t i;

	for (i = 0; i < o->n; i++)
		fprintf(f, "%s--%s", i ? " " : "", o->defs[i].name);
}

/* bash completion generated from the tables above, so it cannot drift from
 * what the parser accepts (tests/cli/run.sh compares it with --help). Works in
 * zsh too after `autoload bashcompinit && bashcompinit`. */
static void print_bash_completion(FILE *f)
{
	size_t i;

	fputs("# bash completion for brakecalc, generated by `brakecalc completion bash`\n"
	      "_brakecalc() {\n"
	      "\tlocal cur prev cmd w i opts\n"
	      "\tcur=${COMP_WORDS[COMP_CWORD]}\n"
	      "\tprev=${COMP_WORDS[COMP_CWORD-1]}\n"
	      "\tcase $prev in\n"
	      "\t-f|--format) COMPREPLY=($(compgen -W 'table csv json' -- \"$cur\")); return ;;\n"
	      "\t-u|--units) COMPREPLY=($(compgen -W 'si us' -- \"$cur\")); return ;;\n"
	      "\t--requirements|-o) COMPREPLY=($(compgen -f -- \"$cur\")); return ;;\n"
	      "\tesac\n"
	      "\tcmd=\n"
	      "\tfor ((i = 1; i < COMP_CWORD; i++)); do\n"
	      "\t\tw=${COMP_WORDS[i]}\n"
	      "\t\tcase $w in\n"
	      "\t\t-f|-u|--format|--units|--load|--set) ((i++)) ;;\n"
	      "\t\t-*) ;;\n"
	      "\t\t*) cmd=$w; break ;;\n"
	      "\t\tesac\n"
	      "\tdone\n"
	      "\tif [[ -z $cmd ]]; then\n"
	      "\t\tif [[ $cur == -* ]]; then\n"
	      "\t\t\tCOMPREPLY=($(compgen -W '-f -u -h ", f);
	put_opts(f, &bc_global_optset);
	fputs("' -- \"$cur\"))\n"
	      "\t\telse\n"
	      "\t\t\tCOMPREPLY=($(compgen -W '", f);
	for (i = 0; i < NCOMMANDS; i++)
		fprintf(f, "%s ", commands[i].name);
	fputs("help completion' -- \"$cur\"))\n"
	      "\t\tfi\n"
	      "\t\treturn\n"
	      "\tfi\n"
	      "\tcase $cmd in\n", f);
	for (i = 0; i < NCOMMANDS; i++) {
		fprintf(f, "\t%s) opts='", commands[i].name);
		put_opts(f, commands[i].opts);
		fputs("' ;;\n", f);
	}
	fputs("\thelp) COMPREPLY=($(compgen -W '", f);
	for (i = 0; i < NCOMMANDS; i++)
		fprintf(f, "%s%s", i ? " " : "", commands[i].name);
	fputs("' -- \"$cur\")); return ;;\n"
	      "\tcompletion) COMPREPLY=($(compgen -W 'bash' -- \"$cur\")); return ;;\n"
	      "\t*) opts= ;;\n"
	      "\tesac\n"
	      "\tif [[ $cur == -* ]]; then\n"
	      "\t\tCOMPREPLY=($(compgen -W \"$opts -f -u -h ", f);
	put_opts(f, &bc_global_optset);
	fputs("\" -- \"$cur\"))\n"
	      "\telse\n"
	      "\t\tCOMPREPLY=($(compgen -f -X '!*.y*ml' -- \"$cur\") $(compgen -d -- \"$cur\"))\n"
	      "\tfi\n"
	      "}\n"
	      "complete -F _brakecalc brakecalc\n", f);
}

static int print_version(FILE *out)
{
	int maj, min, bug;

	bc_opt_lib_version(&maj, &min, &bug);
	fprintf(out, "brakecalc %s\nlibyaml %s (built with %s)\nNLopt %d.%d.%d (built with %s)\n", BC_VERSION,
		bc_ytree_lib_version(), BC_YAML_BUILT, maj, min, bug, BC_NLOPT_BUILT);
	return fflush(out) == 0 ? BC_EXIT_OK : BC_EXIT_USAGE;
}

static const struct bc_cmd *find_cmd(const char *name)
{
	size_t i;

	for (i = 0; i < NCOMMANDS; i++)
		if (strcmp(commands[i].name, name) == 0)
			return &commands[i];
	return NULL;
}

static int unknown_cmd(FILE *err, const char *name)
{
	const char *names[NCOMMANDS];
	const char *hint;
	size_t i;

	for (i = 0; i < NCOMMANDS; i++)
		names[i] = commands[i].name;
	hint = bc_did_you_mean(name, names, NCOMMANDS);
	if (hint)
		fprintf(err, "brakecalc: unknown command '%.60s' (did you mean '%s'?)\n", name, hint);
	else
		fprintf(err, "brakecalc: unknown command '%.60s' (see brakecalc --help)\n", name);
	return BC_EXIT_USAGE;
}

/* Global options that take their value in the next argument. */
static int takes_value(const char *a)
{
	return strcmp(a, "-f") == 0 || strcmp(a, "-u") == 0 || strcmp(a, "--format") == 0 ||
	       strcmp(a, "--units") == 0 || strcmp(a, "--load") == 0 || strcmp(a, "--set") == 0 ||
	       strcmp(a, "-o") == 0 || strcmp(a, "--output") == 0 || strcmp(a, "--table") == 0;
}

static int wants_help(int argc, char **argv)
{
	int i;

	for (i = 1; i < argc; i++) {
		if (strcmp(argv[i], "--") == 0)
			return 0;
		if (strcmp(argv[i], "-h") == 0 || strcmp(argv[i], "--help") == 0)
			return 1;
	}
	return 0;
}

/* --table NAME names one of the document's tables (SPEC 4.18). */
static int check_table(struct bc_cli *c, int rc)
{
	char names[1024];

	if (rc == BC_EXIT_USAGE || c->raw_output || !c->table)
		return rc;
	if (bc_doc_has_table(&c->doc, c->table)) {
		c->doc.pick = c->table;
		return rc;
	}
	bc_doc_table_names(&c->doc, names, sizeof names);
	fprintf(c->err, "brakecalc: --table: no table '%.60s' in %s's output (its tables: %s)\n", c->table,
		c->cmd_name, names);
	return BC_EXIT_USAGE;
}

static int finish_output(struct bc_cli *c, int rc)
{
	rc = check_table(c, rc);
	if (rc != BC_EXIT_USAGE && !c->raw_output && c->output && strcmp(c->output, "-") != 0) {
		/* -o FILE (SPEC 4.18): rendered whole, then written atomically */
		char *buf = NULL;
		size_t len = 0;
		FILE *m = open_memstream(&buf, &len);
		int wr = m ? bc_doc_write(m, &c->doc, c->fmt, c->units) : -1;

		if (m && fclose(m) != 0)
			wr = -1;
		if (wr != 0) {
			fprintf(c->err, "brakecalc: out of memory\n");
			rc = BC_EXIT_USAGE;
		} else if (bc_cli_write_file(c, c->output, buf, len) != 0) {
			fprintf(c->err, "brakecalc: %s\n", c->e.msg);
			rc = BC_EXIT_USAGE;
		}
		free(buf);
		return rc;
	}
	if (rc != BC_EXIT_USAGE && !c->raw_output && bc_doc_write(c->out, &c->doc, c->fmt, c->units) != 0) {
		fprintf(c->err, "brakecalc: out of memory\n");
		rc = BC_EXIT_USAGE;
	}
	if (fflush(c->out) != 0 || ferror(c->out)) {
		fprintf(c->err, "brakecalc: writing output failed: %s\n", strerror(errno));
		rc = BC_EXIT_USAGE;
	}
	return rc;
}

int bc_main(int argc, char **argv, FILE *out, FILE *err)
{
	return bc_run(argc, argv, out, err, NULL);
}

void bc_capture_free(struct bc_capture *cap)
{
	bc_doc_free(&cap->doc);
	if (cap->have_vehicle)
		bc_vehicle_doc_release(&cap->vdoc);
	cap->have_vehicle = false;
}

int bc_run(int argc, char **argv, FILE *out, FILE *err, struct bc_capture *cap)
{
	char *sub_argv[1024];
	struct bc_cli c;
	const struct bc_cmd *cmd;
	int i = 1, j, n = 0, rc;

	if (argc < 2) {
		usage_all(err);
		return BC_EXIT_USAGE;
	}
	if (argc > 1000) {
		fprintf(err, "brakecalc: too many arguments\n");
		return BC_EXIT_USAGE;
	}
	while (i < argc && argv[i][0] == '-' && argv[i][1] != '\0') {
		if (strcmp(argv[i], "--version") == 0)
			return print_version(out);
		if (strcmp(argv[i], "-h") == 0 || strcmp(argv[i], "--help") == 0) {
			usage_all(out);
			return BC_EXIT_OK;
		}
		i += takes_value(argv[i]) ? 2 : 1;
	}
	if (i >= argc) {
		fprintf(err, "brakecalc: missing subcommand (see brakecalc --help)\n");
		return BC_EXIT_USAGE;
	}
	if (strcmp(argv[i], "help") == 0) {
		if (i + 1 >= argc) {
			usage_all(out);
			return BC_EXIT_OK;
		}
		cmd = find_cmd(argv[i + 1]);
		if (!cmd)
			return unknown_cmd(err, argv[i + 1]);
		usage_cmd(out, cmd);
		return BC_EXIT_OK;
	}
	if (strcmp(argv[i], "completion") == 0) {
		if (i + 2 != argc || strcmp(argv[i + 1], "bash") != 0) {
			fprintf(err, "brakecalc: usage: brakecalc completion bash\n");
			return BC_EXIT_USAGE;
		}
		print_bash_completion(out);
		return fflush(out) == 0 && !ferror(out) ? BC_EXIT_OK : BC_EXIT_USAGE;
	}
	cmd = find_cmd(argv[i]);
	if (!cmd)
		return unknown_cmd(err, argv[i]);
	/* argv without the subcommand word: globals may stand on either side. */
	for (j = 0; j < argc; j++)
		if (j != i)
			sub_argv[n++] = argv[j];
	sub_argv[n] = NULL;
	if (wants_help(n, sub_argv)) {
		usage_cmd(out, cmd);
		return BC_EXIT_OK;
	}
	memset(&c, 0, sizeof c);
	c.out = out;
	c.err = err;
	c.cmd_name = cmd->name;
	bc_doc_init(&c.doc);
	c.capture = cap != NULL;
	rc = cmd->run(&c, n, sub_argv);
	if (rc == BC_EXIT_USAGE)
		fprintf(err, "brakecalc: %s\n", c.e.msg);
	if (cap) {
		/* the report's part (SPEC 4.18): its document, not its bytes;
		 * the vehicle lives on with it (the document may name its text) */
		rc = check_table(&c, rc);
		if (rc != BC_EXIT_USAGE && c.raw_output && (fflush(c.out) != 0 || ferror(c.out)))
			rc = BC_EXIT_USAGE;
		cap->doc = c.doc;
		cap->vdoc = c.vdoc;
		cap->have_vehicle = c.have_vehicle;
		cap->raw = c.raw_output;
		return rc;
	}
	rc = finish_output(&c, rc);
	bc_doc_free(&c.doc);
	if (c.keep)
		bc_report_free(c.keep);
	if (c.have_vehicle)
		bc_vehicle_doc_release(&c.vdoc);
	return rc;
}
