# brakecalc: see README.md. `make`, `make check`, `make check-asan`, `make install`.
PREFIX   ?= /usr/local
BINDIR   ?= $(PREFIX)/bin
MANDIR   ?= $(PREFIX)/share/man
BASHCOMPDIR ?= $(PREFIX)/share/bash-completion/completions
CC       ?= cc
PKG_CONFIG ?= pkg-config
CFLAGS   ?= -O2 -g
VERSION  := 0.2.0
YAML_VERSION  := $(shell $(PKG_CONFIG) --modversion yaml-0.1 2>/dev/null || echo unknown)
NLOPT_VERSION := $(shell $(PKG_CONFIG) --modversion nlopt 2>/dev/null || echo unknown)

BC_WARN := -std=c11 -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes \
  -Wmissing-prototypes -Wold-style-definition -Wwrite-strings -Wvla -Wformat=2 \
  -Wundef -Wdouble-promotion -Wfloat-equal -fno-common
BC_CFLAGS := $(BC_WARN) -pthread -ffp-contract=off -D_POSIX_C_SOURCE=200809L \
  -DBC_VERSION='"$(VERSION)"' -DBC_YAML_BUILT='"$(YAML_VERSION)"' -DBC_NLOPT_BUILT='"$(NLOPT_VERSION)"' \
  -Isrc/core -Isrc/io -Isrc/cli \
  $(shell $(PKG_CONFIG) --cflags yaml-0.1 nlopt 2>/dev/null)
ifeq ($(CI),true)
BC_CFLAGS += -Werror
endif
BC_LIBS  := $(shell $(PKG_CONFIG) --libs yaml-0.1 nlopt 2>/dev/null) -lm -pthread
CHECK_CFLAGS := $(shell $(PKG_CONFIG) --cflags check 2>/dev/null)
CHECK_LIBS   := $(shell $(PKG_CONFIG) --libs check 2>/dev/null)

CORE_SRC := $(wildcard src/core/*.c)
IO_SRC   := $(wildcard src/io/*.c)
CLI_SRC  := $(filter-out src/cli/main.c,$(wildcard src/cli/*.c))
LIB_SRC  := $(CORE_SRC) $(IO_SRC) $(CLI_SRC)

# Build directory per flavour so that plain and sanitizer objects never mix.
B        ?= build
LIB_OBJ  := $(LIB_SRC:%.c=$(B)/%.o)
UNIT_SRC := $(wildcard tests/unit/check_*.c)
UNIT_BIN := $(UNIT_SRC:tests/unit/%.c=$(B)/tests/%)
BIN      ?= brakecalc

.PHONY: all check-all check check-unit check-cli check-asan check-valgrind lint-core lint-man \
        fuzz fuzz-smoke check-fuzz-replay \
        install uninstall check-install check-repo fuzz-merge coverage deps bench clean \
        figures check-figures check-render

all: $(BIN) $(B)/brakecalc.bash

# The bash completion script, generated from the dispatcher's option tables.
$(B)/brakecalc.bash: $(BIN)
	./$(BIN) completion bash >$@.tmp && mv $@.tmp $@

# README's test command: everything, plain and instrumented, and a short fuzz run.
check-all: check check-asan check-valgrind check-render fuzz-smoke

$(B)/%.o: %.c $(wildcard src/*/*.h)
	@mkdir -p $(dir $@)
	$(CC) $(BC_CFLAGS) $(CFLAGS) -c $< -o $@

$(B)/libbrakecalc.a: $(LIB_OBJ)
	@rm -f $@
	$(AR) rcs $@ $^

$(BIN): $(B)/src/cli/main.o $(B)/libbrakecalc.a
	$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $^ $(BC_LIBS)

$(B)/tests/%: tests/unit/%.c tests/unit/bc_test.h $(B)/libbrakecalc.a
	@mkdir -p $(dir $@)
	$(CC) $(BC_CFLAGS) $(CHECK_CFLAGS) $(CFLAGS) -Itests/unit $< -o $@ \
	  $(B)/libbrakecalc.a $(BC_LIBS) $(CHECK_LIBS)

check: lint-core lint-man check-repo check-unit check-fuzz-replay check-cli check-install check-figures

# README's pictures: committed SVG under man/figures/, made by the binary.
FIGURES := gillespie-car:force gillespie-car:adhesion surrey-fwd-car:force surrey-fwd-car:adhesion
REPORTS := gillespie-car surrey-fwd-car
FIG_DIR ?= man/figures
figures: $(BIN)
	@mkdir -p $(FIG_DIR)
	@for f in $(FIGURES); do v=$${f%%:*}; k=$${f##*:}; \
	  ./$(BIN) diagram vehicles/$$v.yaml --kind $$k -o $(FIG_DIR)/$$v-$$k.svg || exit 1; done
	@for v in $(REPORTS); do ./$(BIN) report vehicles/$$v.yaml -o $(FIG_DIR)/$$v-report.html; \
	  [ $$? -le 1 ] || exit 1; done
	@echo "figures: $(words $(FIGURES)) diagrams and $(words $(REPORTS)) reports written to $(FIG_DIR)"

# The committed figures are what the binary draws now (else: make figures).
check-figures: $(BIN)
	@d=$$(mktemp -d) && trap 'rm -rf "$$d"' EXIT && \
	$(MAKE) -s figures FIG_DIR=$$d >/dev/null && n=0 && \
	for f in $$d/*.svg $$d/*.html; do cmp -s $$f man/figures/$$(basename $$f) || { echo "check-figures: man/figures/$$(basename $$f) is stale: run make figures"; n=$$((n + 1)); }; done; \
	echo "check-figures: $$(( $(words $(FIGURES)) + $(words $(REPORTS)) - n )) passed, $$n failed"; [ $$n -eq 0 ]

# Every diagram kind of every shipped vehicle in a real renderer (a
# combination's two: the two-support kinds refuse it, SPEC 4.15).
check-render: $(BIN)
	@d=$$(mktemp -d) && trap 'rm -rf "$$d"' EXIT && \
	for v in vehicles/*.yaml; do kinds="force adhesion efficiency coefficient"; \
	  grep -q '^units:' $$v && kinds="efficiency coefficient"; \
	  for k in $$kinds; do \
	  ./$(BIN) diagram $$v --kind $$k -o $$d/$$(basename $$v .yaml)-$$k.svg || exit 1; done; done && \
	sh scripts/render-diagram.sh $$d/*.svg && \
	sh scripts/render-report.sh $(foreach v,$(REPORTS),man/figures/$(v)-report.html)

check-repo:
	@sh scripts/check-repo.sh

check-unit: $(UNIT_BIN)
	@set -e; for t in $(UNIT_BIN); do echo "== $$t"; $(TEST_WRAP) $$t; done

$(B)/tests/jget: tests/cli/jget.c
	@mkdir -p $(dir $@)
	$(CC) -std=c11 -O2 -Wall -Wextra -o $@ $<

# the equivalence test's generator: a two-axle file in the axles form (SPEC 4.14)
$(B)/tests/axles_form: tests/cli/axles_form.c $(B)/libbrakecalc.a
	@mkdir -p $(dir $@)
	$(CC) $(BC_CFLAGS) $(CFLAGS) $< -o $@ $(B)/libbrakecalc.a $(BC_LIBS)

$(B)/tests/peakmem: tests/cli/peakmem.c
	@mkdir -p $(dir $@)
	$(CC) -std=c11 -D_GNU_SOURCE -O2 -Wall -Wextra -o $@ $<

check-cli: $(BIN) $(B)/tests/jget $(B)/tests/peakmem $(B)/tests/axles_form
	@BRAKECALC="$(TEST_WRAP) $(abspath $(BIN))" JGET=$(abspath $(B))/tests/jget \
	  AXLES_FORM=$(abspath $(B))/tests/axles_form \
	  PEAKMEM=$(abspath $(B))/tests/peakmem MEMCHECK=$(if $(TEST_WRAP)$(findstring sanitize,$(CFLAGS)),no,yes) \
	  sh tests/cli/run.sh

# ---- fuzzing (issue: robustness) ----
FUZZ_TARGETS := units vehicle cli
FUZZ_CC      ?= clang
FB           := build-fuzz
FUZZ_SECONDS ?= 20
FUZZ_FLAGS   := -fsanitize=address,undefined -fno-sanitize-recover=all -g -O1
FUZZ_LIB_OBJ := $(LIB_SRC:%.c=$(FB)/%.o)

# The regression corpus (every input that once crashed) and the seed corpus,
# replayed through each target with the normal compiler by `make check`.
REPLAY_BIN := $(FUZZ_TARGETS:%=$(B)/tests/replay_%)
$(B)/tests/replay_%: tests/fuzz/fuzz_%.c tests/fuzz/replay.c $(B)/libbrakecalc.a
	@mkdir -p $(dir $@)
	$(CC) $(BC_CFLAGS) $(CFLAGS) $(LDFLAGS) tests/fuzz/fuzz_$*.c tests/fuzz/replay.c -o $@ $(B)/libbrakecalc.a $(BC_LIBS)

check-fuzz-replay: $(REPLAY_BIN)
	@set -e; for t in $(FUZZ_TARGETS); do \
	  files=$$(ls tests/fuzz/corpus/$$t/* tests/fuzz/regress/$$t/* 2>/dev/null || true); \
	  printf "== fuzz replay %s: " $$t; $(TEST_WRAP) $(B)/tests/replay_$$t $$files; done

$(FB)/%.o: %.c $(wildcard src/*/*.h)
	@mkdir -p $(dir $@)
	$(FUZZ_CC) $(BC_CFLAGS) $(FUZZ_FLAGS) -fsanitize=fuzzer-no-link -c $< -o $@

$(FB)/fuzz_%: tests/fuzz/fuzz_%.c $(FUZZ_LIB_OBJ)
	$(FUZZ_CC) $(BC_CFLAGS) $(FUZZ_FLAGS) -fsanitize=fuzzer $^ -o $@ $(BC_LIBS)

fuzz: $(FUZZ_TARGETS:%=$(FB)/fuzz_%)

.SECONDARY: $(FUZZ_LIB_OBJ)

# Each target for FUZZ_SECONDS from the seed corpus (new inputs go to
# build-fuzz/work, crashes to build-fuzz/crash-*).
fuzz-smoke: fuzz
	@set -e; for t in $(FUZZ_TARGETS); do \
	  mkdir -p $(FB)/work/$$t; \
	  echo "== fuzz $$t for $(FUZZ_SECONDS) s"; \
	  ./$(FB)/fuzz_$$t -max_total_time=$(FUZZ_SECONDS) -timeout=10 -rss_limit_mb=2048 \
	    $$(test -f tests/fuzz/$$t.dict && echo -dict=tests/fuzz/$$t.dict) \
	    -artifact_prefix=$(FB)/crash-$$t- -print_final_stats=1 $(FB)/work/$$t tests/fuzz/corpus/$$t 2>&1 | \
	    grep -E '^(stat::number_of_executed_units|stat::peak_rss_mb|==|SUMMARY|Done)' || true; \
	  if ls $(FB)/crash-$$t-* >/dev/null 2>&1; then echo "fuzz $$t: crash found"; exit 1; fi; \
	done; \
	echo "fuzz-smoke: $(words $(FUZZ_TARGETS)) passed, 0 failed"

# Minimise what fuzz runs found (build-fuzz/work) into the seed corpus; run by
# hand, then review and commit tests/fuzz/corpus.
fuzz-merge: fuzz
	@set -e; for t in $(FUZZ_TARGETS); do \
	  mkdir -p $(FB)/work/$$t; \
	  ./$(FB)/fuzz_$$t -merge=1 -timeout=10 -rss_limit_mb=2048 tests/fuzz/corpus/$$t $(FB)/work/$$t 2>&1 | \
	    grep -E '^MERGE-OUTER: [0-9]+ new files' || true; \
	done

# Line and branch coverage of the test suite (gcc --coverage; gcovr when
# installed, else gcov's own summary).
coverage:
	rm -rf build-cov
	$(MAKE) B=build-cov BIN=build-cov/brakecalc CFLAGS="-O0 -g --coverage" LDFLAGS="--coverage" \
	  check-unit check-fuzz-replay check-cli >build-cov.log 2>&1 || { tail -20 build-cov.log; exit 1; }
	@if command -v gcovr >/dev/null 2>&1; then \
	  gcovr -r . --object-directory build-cov --filter 'src/' -b; \
	  echo "src/core (goal: 95 % of lines, 90 % of branches):"; \
	  gcovr -r . --object-directory build-cov --filter 'src/core/' -s | grep -E '^(lines|branches):'; \
	else for f in $(LIB_SRC); do gcov -b -n -o build-cov/$$(dirname $$f) $$f | sed -n "/File '$$(echo $$f | sed 's|/|\\/|g')'/,/^$$/p"; done; fi
	@rm -f build-cov.log and UndefinedBehaviorSanitizer.
check-asan:
	$(MAKE) B=build-asan BIN=build-asan/brakecalc \
	  CFLAGS="-O1 -g -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer" \
	  LDFLAGS="-fsanitize=address,undefined" check-unit check-fuzz-replay check-cli

# Same suite under valgrind (Check must not fork there).
check-valgrind: $(BIN) $(UNIT_BIN)
	CK_FORK=no $(MAKE) TEST_WRAP="valgrind -q --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite" \
	  check-unit check-fuzz-replay check-cli

# The physics core does no I/O, never exits and keeps no globals.
lint-core:
	@if grep -nE '#include <stdio.h>|[^_a-z]exit *\(|printf|fopen|getenv|malloc|calloc|realloc' src/core/*.c src/core/*.h; then \
	  echo "lint-core: the core must not do I/O, exit or allocate"; exit 1; fi
	@if grep -nE '^(static )?(const )?[a-z_]+ [a-z_]+ *(\[[^]]*\])? *=' src/core/*.c | grep -v 'static const' ; then \
	  echo "lint-core: no mutable file-scope variables in the core"; exit 1; fi
	@echo "lint-core: ok"

lint-man:
	@if command -v mandoc >/dev/null 2>&1; then \
	  mandoc -Tlint -Wwarning man/brakecalc.1 man/brakecalc-vehicle.5 && echo "lint-man: ok"; \
	elif command -v groff >/dev/null 2>&1; then \
	  groff -ww -z -man man/brakecalc.1 man/brakecalc-vehicle.5 && echo "lint-man: ok (groff)"; \
	else echo "lint-man: skipped (neither mandoc nor groff)"; fi

bench: $(BIN) $(B)/bench_core $(B)/hello
	@$(B)/bench_core
	@echo
	@HELLO=$(B)/hello sh scripts/bench.sh ./$(BIN)

$(B)/bench_core: tests/bench/bench_core.c $(B)/libbrakecalc.a
	$(CC) $(BC_CFLAGS) $(CFLAGS) $< -o $@ $(B)/libbrakecalc.a $(BC_LIBS)

# the cost of starting any C process, beside every subcommand's time
$(B)/hello: tests/bench/hello.c
	$(CC) $(CFLAGS) $< -o $@

INSTALLED := $(BINDIR)/brakecalc $(MANDIR)/man1/brakecalc.1 $(MANDIR)/man5/brakecalc-vehicle.5 \
  $(BASHCOMPDIR)/brakecalc

install: $(BIN) $(B)/brakecalc.bash
	install -d $(DESTDIR)$(BINDIR) $(DESTDIR)$(MANDIR)/man1 $(DESTDIR)$(MANDIR)/man5 $(DESTDIR)$(BASHCOMPDIR)
	install -m 755 $(BIN) $(DESTDIR)$(BINDIR)/brakecalc
	install -m 644 man/brakecalc.1 $(DESTDIR)$(MANDIR)/man1/brakecalc.1
	install -m 644 man/brakecalc-vehicle.5 $(DESTDIR)$(MANDIR)/man5/brakecalc-vehicle.5
	install -m 644 $(B)/brakecalc.bash $(DESTDIR)$(BASHCOMPDIR)/brakecalc

# Removes exactly the files install put there (folders stay: they may be shared).
uninstall:
	rm -f $(INSTALLED:%=$(DESTDIR)%)

# install and uninstall into a temporary DESTDIR: the files land where they
# should, the installed binary runs, and uninstall removes them and nothing else.
check-install: $(BIN) $(B)/brakecalc.bash
	@d=$$(mktemp -d) && trap 'rm -rf "$$d"' EXIT && r=$$d/root && \
	$(MAKE) -s install DESTDIR=$$r PREFIX=/usr/local >/dev/null && \
	for f in $(INSTALLED); do test -f $$r$$f || { echo "check-install: $$f missing"; exit 1; }; done && \
	test "$$(find $$r -type f | wc -l)" -eq $(words $(INSTALLED)) || { echo "check-install: extra files"; find $$r -type f; exit 1; }; \
	$$r/usr/local/bin/brakecalc --version >/dev/null || { echo "check-install: installed binary fails"; exit 1; }; \
	mkdir -p $$r/usr/local/share/keep && touch $$r/usr/local/share/keep/other; \
	$(MAKE) -s uninstall DESTDIR=$$r PREFIX=/usr/local >/dev/null; \
	left=$$(find $$r -type f ! -name other); \
	if [ -n "$$left" ]; then echo "check-install: uninstall left $$left"; exit 1; fi; \
	test -f $$r/usr/local/share/keep/other || { echo "check-install: uninstall removed a file it did not install"; exit 1; }; \
	echo "check-install: 2 passed, 0 failed"

deps:
	@sh scripts/deps.sh

clean:
	rm -rf build build-asan build-fuzz build-cov build-cov.log brakecalc
