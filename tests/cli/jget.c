/* Test tool: validate JSON (RFC 8259) and print the value at a dotted path.
 *   jget FILE            exit 0 when FILE is one valid JSON value
 *   jget FILE a.3.b      print that value (strings unquoted, raw numbers)
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *p;
static int depth;

static void ws(void)
{
	while (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r')
		p++;
}

static int value(void);

static int string(void)
{
	if (*p != '"')
		return -1;
	for (p++; *p != '"'; p++) {
		if ((unsigned char)*p < 0x20)
			return -1;
		if (*p == '\\') {
			p++;
			if (*p == 'u') {
				for (int i = 1; i <= 4; i++)
					if (!strchr("0123456789abcdefABCDEF", p[i]) || !p[i])
						return -1;
				p += 4;
			} else if (!*p || !strchr("\"\\/bfnrt", *p)) {
				return -1;
			}
		}
	}
	p++;
	return 0;
}

static int number(void)
{
	const char *s = p;

	if (*p == '-')
		p++;
	if (*p == '0')
		p++;
	else if (*p >= '1' && *p <= '9')
		while (*p >= '0' && *p <= '9')
			p++;
	else
		return -1;
	if (*p == '.') {
		p++;
		if (!(*p >= '0' && *p <= '9'))
			return -1;
		while (*p >= '0' && *p <= '9')
			p++;
	}
	if (*p == 'e' || *p == 'E') {
		p++;
		if (*p == '+' || *p == '-')
			p++;
		if (!(*p >= '0' && *p <= '9'))
			return -1;
		while (*p >= '0' && *p <= '9')
			p++;
	}
	return p > s ? 0 : -1;
}

static int value(void)
{
	int rc = 0;

	if (++depth > 200)
		return -1;
	ws();
	if (*p == '{' || *p == '[') {
		char close = *p == '{' ? '}' : ']';
		int obj = *p == '{';

		p++;
		ws();
		if (*p == close) {
			p++;
		} else {
			for (;;) {
				ws();
				if (obj) {
					if (string())
						return -1;
					ws();
					if (*p++ != ':')
						return -1;
				}
				if (value())
					return -1;
				ws();
				if (*p == ',') {
					p++;
					continue;
				}
				if (*p++ != close)
					return -1;
				break;
			}
		}
	} else if (*p == '"') {
		rc = string();
	} else if (!strncmp(p, "true", 4) || !strncmp(p, "null", 4)) {
		p += 4;
	} else if (!strncmp(p, "false", 5)) {
		p += 5;
	} else {
		rc = number();
	}
	depth--;
	return rc;
}

/* Find key (or index) inside the value at p; leaves p at the member value. */
static int member(const char *key)
{
	ws();
	if (*p == '{') {
		p++;
		for (;;) {
			const char *k;
			size_t kl;

			ws();
			if (*p != '"')
				return -1;
			k = p + 1;
			if (string())
				return -1;
			kl = (size_t)(p - 1 - k);
			ws();
			p++; /* ':' */
			ws();
			if (kl == strlen(key) && !strncmp(k, key, kl))
				return 0;
			if (value())
				return -1;
			ws();
			if (*p++ != ',')
				return -1;
		}
	}
	if (*p == '[') {
		long idx = atol(key), i;

		p++;
		for (i = 0;; i++) {
			ws();
			if (*p == ']')
				return -1;
			if (i == idx)
				return 0;
			if (value())
				return -1;
			ws();
			if (*p++ != ',')
				return -1;
		}
	}
	return -1;
}

int main(int argc, char **argv)
{
	static char buf[64 << 20];
	FILE *f;
	size_t n;
	const char *start, *end;
	char path[1024], *tok;

	if (argc < 2 || !(f = fopen(argv[1], "rb")))
		return 2;
	n = fread(buf, 1, sizeof buf - 1, f);
	fclose(f);
	buf[n] = '\0';
	p = buf;
	if (value())
		return fprintf(stderr, "jget: invalid JSON near byte %ld\n", (long)(p - buf)), 1;
	ws();
	if (*p)
		return fprintf(stderr, "jget: trailing data after the JSON value\n"), 1;
	if (argc < 3)
		return 0;
	snprintf(path, sizeof path, "%s", argv[2]);
	p = buf;
	for (tok = strtok(path, "."); tok; tok = strtok(NULL, "."))
		if (member(tok))
			return fprintf(stderr, "jget: no '%s' in %s\n", argv[2], argv[1]), 3;
	ws();
	start = p;
	value();
	end = p;
	if (*start == '"')
		start++, end--;
	printf("%.*s\n", (int)(end - start), start);
	return 0;
}
