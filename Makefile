# MAST — thin wrapper over CMake. `make run` and `make test` each do the whole set-up.
BUILD_DIR ?= build
BUILD_TYPE ?= Release
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
SCENARIO ?= scenarios/vega_ssms.json
OUT ?= out/$(basename $(notdir $(SCENARIO)))

# Debian 12 packages the build needs (checked with dpkg, installed only when missing).
DEB_PKGS := build-essential cmake pkg-config libode-dev libeigen3-dev libccd-dev \
            nlohmann-json3-dev doctest-dev libjs-three libjs-chart.js
# what `make test-browser` needs on top (headless Chromium opens the reports)
BROWSER_PKGS := chromium python3

.PHONY: all deps configure build test test-asan test-browser run bench bench-quick clean

all: build

deps:
	@missing=""; \
	for p in $(DEB_PKGS); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "make deps: installing missing Debian packages:$$missing"; \
	  if [ "$$(id -u)" != "0" ]; then echo "make deps: run as root (or install:$$missing)" >&2; exit 1; fi; \
	  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $$missing; \
	fi

$(BUILD_DIR)/CMakeCache.txt:
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=$(BUILD_TYPE)

configure: deps $(BUILD_DIR)/CMakeCache.txt

build: configure
	cmake --build $(BUILD_DIR) -j $(JOBS)

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

# the test suite under AddressSanitizer and UndefinedBehaviorSanitizer (a build of its own)
ASAN_FLAGS := -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
test-asan: deps
	cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS="$(ASAN_FLAGS)" \
	  -DCMAKE_C_FLAGS="$(ASAN_FLAGS)" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
	  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined"
	cmake --build build-asan -j $(JOBS) --target mast_tests mast
	cd build-asan && ASAN_OPTIONS=detect_leaks=1 ./mast_tests

run: build
	$(BUILD_DIR)/mast run $(SCENARIO) --out $(OUT) --report

# the visual report in headless Chromium: the reports of vega_ssms, collision_case and a small
# campaign, their self-tests (#selftest) and screenshots in $(BUILD_DIR)/browser
test-browser: build
	@$(MAKE) --no-print-directory deps DEB_PKGS="$(BROWSER_PKGS)"
	python3 test/browser/run_browser_tests.py --mast $(BUILD_DIR)/mast --source . --out $(BUILD_DIR)/browser

# every figure of docs/performance.md, with the brute-force baseline (~15 min on 2 free cores);
# writes bench/results.json
bench: build
	$(BUILD_DIR)/mast_bench

# the same without the baseline and with shorter campaigns (~1 min); writes build/bench_quick.json
bench-quick: build
	$(BUILD_DIR)/mast_bench --quick --out $(BUILD_DIR)/bench_quick.json

clean:
	rm -rf $(BUILD_DIR) build-asan out
