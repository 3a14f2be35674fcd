#include <stdio.h>

#include "cli.h"

int main(int argc, char **argv)
{
	int rc = bc_main(argc, argv, stdout, stderr);

	if (fclose(stdout) != 0 && rc == BC_EXIT_OK) {
		fputs("brakecalc: writing output failed\n", stderr);
		rc = BC_EXIT_USAGE;
	}
	return rc;
}
