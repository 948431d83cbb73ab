# The two commands of the README's quick start. Both install what is missing first.
BUILD ?= build
JOBS ?= $(shell nproc)

.PHONY: all deps configure build test demo clean bench fuzz fuzz-styles test-sanitized

all: build

deps:
	@bash scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSTYLC_WITH_RUNTIME=ON >/dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

test: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

demo: build
	@bash scripts/demo.sh $(BUILD)

# Regenerates docs/accuracy-vs-time.md (minutes; run on a quiet machine).
bench: build
	@bash scripts/measure-accuracy.sh $(BUILD)

# Long runs, reported in docs/accuracy-vs-time.md: libFuzzer on the front-end (FUZZ_SECONDS), and
# the random style generator against the CPU reference (STYLES).
fuzz: deps
	@bash scripts/fuzz.sh

fuzz-styles: build
	@bash scripts/fuzz-styles.sh $(BUILD)

# The whole test suite under AddressSanitizer and UndefinedBehaviorSanitizer (build-sanitized/).
test-sanitized: deps
	@bash scripts/test-sanitized.sh

clean:
	rm -rf $(BUILD) out
