# The two commands of the README:
#   make check   install what is missing, build, and check student/sheet1
#   make test    install what is missing, build, and run every test
#   make package a .deb of the command and the public sheets, in build/
#   make golden  rewrite the report tests' golden files (tests/data/golden/)
# and the sanitizer checks of CI (clang; one build folder serves both):
#   make sanitize   the unit tests and the fuzz regressions under ASan and UBSan
#   make fuzz       each fuzzer for FUZZ_SECONDS, FUZZ_JOBS of them at once
BUILD ?= build
JOBS  ?= $(shell nproc 2>/dev/null || echo 2)
SHADERGRADE := $(BUILD)/bin/shadergrade

SANITIZE_BUILD ?= build-sanitize
FUZZ_SECONDS ?= 60
FUZZ_JOBS ?= $(JOBS)
FUZZERS := spec archive glsl image
# Every module with unit tests.
UNIT_TESTS := core protocol lang submissions image compare mesh glsl render texture lean uvspace normalbake stereo preview spec contract pipeline report calibrate scaffold batch
# Leaks inside the uninstrumented libraries are theirs (tests/sanitize/lsan.supp);
# UB aborts at the first report (-fno-sanitize-recover), with a stack.
# intercept_tls_get_addr=0: with __tls_get_addr intercepted, the runtime of
# clang 14 records a nonsense range for a dynamic TLS block of a library that
# EGL loads, and LeakSanitizer's tracer then dies reading it at exit ("Tracer
# caught signal 11"; one run in three of an EGL render test on a loaded
# machine). Without it the dynamic TLS of dlopened libraries is no root of the
# leak scan; the static TLS of the program and the libraries it links still is.
ASAN_SETTINGS := detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1
SANITIZER_ENV := ASAN_OPTIONS=$(ASAN_SETTINGS):intercept_tls_get_addr=0 \
  LSAN_OPTIONS=suppressions=$(CURDIR)/tests/sanitize/lsan.supp:print_suppressions=0 \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1

.PHONY: all setup build check test golden bench clean sanitize fuzz package

all: build

setup:
	@scripts/setup.sh

# Stamped by the generated Makefile, not the cache: a failed configure leaves a
# cache behind but no Makefile, and the next run configures again.
$(BUILD)/Makefile:
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release

build: setup $(BUILD)/Makefile
	cmake --build $(BUILD) -j $(JOBS)

check: build
	@$(SHADERGRADE) check $(ARGS)

test:
	@scripts/setup.sh --test
	$(MAKE) build
	@scripts/untracked-files.sh > $(BUILD)/untracked-before-tests.txt
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)
	@scripts/untracked-files.sh --since $(BUILD)/untracked-before-tests.txt
	@echo; echo "Calibration margins (full tables in $(BUILD)/calibration/):"
	@grep -hE '^(renderer|task |  (worst correct:|weakest mistake:|margin ))' $(BUILD)/calibration/*/*.txt

# The golden files hold the whole output of the reports for fixed results;
# this writes what the reports say now over them, for review with git diff.
golden: setup $(BUILD)/Makefile
	cmake --build $(BUILD) -j $(JOBS) --target sg_report_tests
	SHADERGRADE_UPDATE_GOLDEN=1 ctest --test-dir $(BUILD) -R Golden --output-on-failure
	@git status --short -- tests/data/golden 2>/dev/null || true

$(SANITIZE_BUILD)/Makefile:
	CC=clang CXX=clang++ cmake -S . -B $(SANITIZE_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DSHADERGRADE_SANITIZE=ON -DSHADERGRADE_FUZZ=ON -DSHADERGRADE_BUILD_BENCHMARKS=OFF

# The build runs the test binaries too (gtest_discover_tests lists their
# tests), so it needs the sanitizer settings as well.
sanitize:
	@scripts/setup.sh --sanitize
	$(MAKE) $(SANITIZE_BUILD)/Makefile
	$(SANITIZER_ENV) cmake --build $(SANITIZE_BUILD) -j $(JOBS) \
	  --target $(UNIT_TESTS:%=sg_%_tests) $(FUZZERS:%=%_replay)
	@scripts/untracked-files.sh > $(SANITIZE_BUILD)/untracked-before-tests.txt
	$(SANITIZER_ENV) ctest --test-dir $(SANITIZE_BUILD) -L 'unit|fuzz-replay' \
	  --output-on-failure -j $(JOBS)
	@scripts/untracked-files.sh --since $(SANITIZE_BUILD)/untracked-before-tests.txt

fuzz:
	@scripts/setup.sh --sanitize
	$(MAKE) $(SANITIZE_BUILD)/Makefile
	cmake --build $(SANITIZE_BUILD) -j $(JOBS) --target $(FUZZERS:%=%_fuzz)
	$(SANITIZER_ENV) tests/fuzz/run_fuzzers.sh $(SANITIZE_BUILD) $(FUZZ_SECONDS) $(FUZZ_JOBS) $(FUZZERS)

# build/shadergrade_<version>_<arch>.deb for this release (apt-get install ./build/shadergrade_*.deb)
package: build
	cmake --build $(BUILD) --target shadergrade-package-data
	cd $(BUILD) && cpack -G DEB
	@ls -l $(BUILD)/shadergrade_*.deb

bench: build
	$(BUILD)/bin/check_bench
	$(BUILD)/bin/flip_bench

clean:
	rm -rf $(BUILD) $(SANITIZE_BUILD) out
