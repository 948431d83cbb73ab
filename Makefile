# The two commands of the README's quick start. Both install what is missing first.
BUILD ?= build
JOBS ?= $(shell nproc)

.PHONY: all deps configure build test demo clean bench bench-startup bench-live bench-fit fuzz fuzz-styles test-sanitized mutants corpus

all: build

deps:
	@echo "make: checking the Debian packages stylc needs (scripts/install-deps.sh)"
	@bash scripts/install-deps.sh

configure: deps
	@echo "make: configuring $(BUILD)/"
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSTYLC_WITH_RUNTIME=ON >/dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

test: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# Only what the demo runs (stylc, stylrun and the image module), not the tests and benchmarks.
demo: configure
	@echo "make: building stylc and stylrun ($(JOBS) jobs; the tests and benchmarks are left for make test)"
	@cmake --build $(BUILD) -j $(JOBS) --target stylc stylrun stylc_image
	@bash scripts/demo.sh $(BUILD)

# Regenerates docs/accuracy-vs-time.md (minutes; run on a quiet machine).
bench: build
	@bash scripts/measure-accuracy.sh $(BUILD)

# Process start-up and per-style compile time against glslangValidator (docs/build-systems.md).
bench-live: build
	@node bench/live/latency.mjs --out $(BUILD)/live-latency.md
	@python3 scripts/replace-doc-section.py docs/live.md '<!-- latency:begin -->' '<!-- latency:end -->' "$$(cat $(BUILD)/live-latency.md)"

# stylfit against ground truth (cases A-H of docs/fit.md), 8 to 20 minutes on lavapipe (2 shared cores).
bench-fit: build
	@$(BUILD)/bin/stylc_bench_fit --out $(BUILD)/fit-bench.md --images docs/images
	@python3 scripts/replace-doc-section.py docs/fit.md '<!-- fit:begin -->' '<!-- fit:end -->' "$$(cat $(BUILD)/fit-bench.md)"

bench-startup: build
	@python3 bench/startup/startup.py $(BUILD) --out $(BUILD)/startup.md
	@python3 scripts/replace-doc-section.py docs/build-systems.md '<!-- startup:begin -->' '<!-- startup:end -->' "$$(cat $(BUILD)/startup.md)"

# Long runs, reported in docs/accuracy-vs-time.md: libFuzzer on the front-end (FUZZ_SECONDS), and
# the random style generator against the CPU reference (STYLES).
fuzz: deps
	@bash scripts/fuzz.sh $(or $(FUZZ_TARGET),compile)

fuzz-styles: build
	@bash scripts/fuzz-styles.sh $(BUILD)

# The conformance corpus for Vulkan drivers (docs/conformance.md): every example style and 300
# generated ones recorded on lavapipe into build/corpus/, then replayed there (minutes).
corpus: build
	@bash scripts/conformance-corpus.sh $(BUILD)

# The mutant run (docs/independent-checks.md): a test-only build with the deliberate compiler
# faults of compiler/src/mutants/ compiled in, each switched on in turn against --validate and
# the independent checks; fails unless every one is caught. About half an hour on 2 cores.
MUTANTS_BUILD ?= build-mutants
mutants: deps
	@cmake -S . -B $(MUTANTS_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSTYLC_MUTANTS=ON -DSTYLC_WITH_CLIENTS=OFF -DSTYLC_WITH_BENCH=OFF >/dev/null
	@cmake --build $(MUTANTS_BUILD) -j $(JOBS) --target stylc stylrun stylc_mutants stylc_exact_atlas_tests stylc_style_reference_tests
	@python3 tests/mutants/run_mutants.py $(MUTANTS_BUILD) --doc

# The whole test suite under AddressSanitizer and UndefinedBehaviorSanitizer (build-sanitized/).
test-sanitized: deps
	@bash scripts/test-sanitized.sh

clean:
	rm -rf $(BUILD) out
