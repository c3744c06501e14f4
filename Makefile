# The two commands of the README:
#   make check   install what is missing, build, and check student/sheet1
#   make test    install what is missing, build, and run every test
BUILD ?= build
JOBS  ?= $(shell nproc 2>/dev/null || echo 2)
SHADERGRADE := $(BUILD)/bin/shadergrade

.PHONY: all setup build check test bench clean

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
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)
	@echo; echo "Calibration margins (full tables in $(BUILD)/calibration/):"
	@grep -hE '^(renderer|task |  (worst correct:|weakest mistake:|margin ))' $(BUILD)/calibration/*.txt

bench: build
	$(BUILD)/bin/check_bench
	$(BUILD)/bin/flip_bench

clean:
	rm -rf $(BUILD) out
