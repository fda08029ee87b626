# MAST — thin wrapper over CMake. `make run` and `make test` each do the whole set-up.
BUILD_DIR ?= build
BUILD_TYPE ?= Release
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
SCENARIO ?= scenarios/vega_ssms.json
OUT ?= out/$(basename $(notdir $(SCENARIO)))

# Debian 12 packages the build needs (checked with dpkg, installed only when missing).
DEB_PKGS := build-essential cmake pkg-config libode-dev libeigen3-dev libccd-dev \
            nlohmann-json3-dev doctest-dev libjs-three libjs-chart.js libnlopt-dev libopenmpi-dev openmpi-bin \
            python3-numpy python3-pip python3-setuptools python3-wheel python3-scipy
# (python3-numpy: the Python module's arrays (bindings_c/python, optional there, tested with it);
# python3-pip, -setuptools, -wheel: `pip install bindings_c/python` offline, tested by make test;
# python3-scipy: the independent DOP853 propagation of make bench-free-bodies)
# what `make test-browser` needs on top (headless Chromium opens the reports)
BROWSER_PKGS := chromium python3

.PHONY: all deps configure build test test-asan test-tsan test-browser fuzz run bench bench-quick bench-rideshare bench-free-bodies clean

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

# --- sanitizer builds (each in a build directory of its own; see docs/robustness.md) --------
# Debug-info builds at -O1: fast enough to run the whole suite, precise enough for reports.
# MAST_BUILD_BENCH=OFF: the benchmarks are not built (nothing runs them here).
SAN_CMAKE := -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMAST_BUILD_BENCH=OFF \
             -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g"

# the whole suite under AddressSanitizer + UndefinedBehaviorSanitizer: every report is fatal
# (-fno-sanitize-recover=all), so a report fails its test. The Python example is left out: a
# python3 interpreter cannot load an ASan-instrumented libmast.so without LD_PRELOAD tricks.
ASAN_FLAGS := -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
ASAN_ENV := ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:strict_string_checks=1 \
            UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
test-asan: deps
	cmake -S . -B build-asan $(SAN_CMAKE) -DCMAKE_CXX_FLAGS="$(ASAN_FLAGS)" \
	  -DCMAKE_C_FLAGS="$(ASAN_FLAGS)" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
	  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined"
	cmake --build build-asan -j $(JOBS)
	cd build-asan && $(ASAN_ENV) ctest --output-on-failure -j $(JOBS) -E '^c_api\.python_example$$'

# ThreadSanitizer on the code that runs concurrently: two simulations on two threads through
# the C ABI (c_api_threads_test), two threads reading one handle (c_api_const_threads_test), batch campaigns on worker threads (c_api_mc_threads_test),
# and the campaign tests (test/mc: forked workers and worker threads, SIGKILL/SIGINT + resume,
# the directory lock; mast_tests_mc, with the mast binary instrumented too).
# test/tsan.supp holds the (justified) suppressions for the uninstrumented Debian libode.
TSAN_FLAGS := -fsanitize=thread -fno-omit-frame-pointer
TSAN_ENV := TSAN_OPTIONS="halt_on_error=1 exitcode=66 second_deadlock_stack=1 suppressions=$(CURDIR)/test/tsan.supp"
test-tsan: deps
	cmake -S . -B build-tsan $(SAN_CMAKE) -DCMAKE_CXX_FLAGS="$(TSAN_FLAGS)" \
	  -DCMAKE_C_FLAGS="$(TSAN_FLAGS)" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=thread" \
	  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=thread"
	cmake --build build-tsan -j $(JOBS) --target mast_tests_mc mast c_api_threads_test \
	  c_api_mc_threads_test c_api_const_threads_test
	cd build-tsan && $(TSAN_ENV) ./c_api_threads_test
	cd build-tsan && $(TSAN_ENV) ./c_api_const_threads_test
	cd build-tsan && $(TSAN_ENV) ./c_api_mc_threads_test
	cd build-tsan && $(TSAN_ENV) ./mast_tests_mc

# libFuzzer on the scenario loader and the assembly (fuzz/scenario_fuzz.cpp), FUZZ_TIME seconds
# from a seed corpus: the shipped scenarios, the bad-input catalogue (written by its test in
# $(BUILD_DIR)/test_tmp/robustness/catalogue) and the stored regressions. clang-14 and
# libclang-rt-14-dev (Debian) are needed. Not part of .ci/run: fuzzing is not deterministic.
FUZZ_TIME ?= 60
FUZZ_FLAGS := -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all \
              -fno-omit-frame-pointer
FUZZ_DIR := build-fuzz
fuzz: build
	CC=clang-14 CXX=clang++-14 cmake -S . -B $(FUZZ_DIR) -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DMAST_BUILD_BENCH=OFF -DMAST_FUZZ=ON -DCMAKE_CXX_FLAGS="$(FUZZ_FLAGS)" \
	  -DCMAKE_C_FLAGS="$(FUZZ_FLAGS)" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined"
	cmake --build $(FUZZ_DIR) -j $(JOBS) --target mast_fuzz_scenario
	cd $(BUILD_DIR) && ./mast_tests -sf='*/bad_input_catalogue_test.cpp' > /dev/null
	rm -rf $(FUZZ_DIR)/seeds && mkdir -p $(FUZZ_DIR)/seeds $(FUZZ_DIR)/corpus $(FUZZ_DIR)/crashes
	find scenarios test/robustness/fuzz_regressions $(BUILD_DIR)/test_tmp/robustness/catalogue \
	  -maxdepth 1 -type f -size -128k ! -name '*.md' -exec cp {} $(FUZZ_DIR)/seeds/ \;
	$(FUZZ_DIR)/mast_fuzz_scenario $(FUZZ_DIR)/corpus $(FUZZ_DIR)/seeds -dict=fuzz/json.dict \
	  -max_total_time=$(FUZZ_TIME) -max_len=131072 -timeout=10 -rss_limit_mb=2048 \
	  -artifact_prefix=$(FUZZ_DIR)/crashes/ -print_final_stats=1 < /dev/null

run: build
	$(BUILD_DIR)/mast run $(SCENARIO) --out $(OUT) --report --force

# the visual report in headless Chromium: the reports of vega_ssms, collision_case and a small
# campaign, their self-tests (#selftest) and screenshots in $(BUILD_DIR)/browser
test-browser: build
	@$(MAKE) --no-print-directory deps DEB_PKGS="$(BROWSER_PKGS)"
	python3 test/browser/run_browser_tests.py --mast $(BUILD_DIR)/mast --source . --out $(BUILD_DIR)/browser

# every figure of docs/performance.md, with the brute-force baseline (~15 min on 2 free cores);
# writes bench/results.json
bench: build
	$(BUILD_DIR)/mast_bench

# the rideshare of 50 and 150 payloads alone (issue 16); writes build/bench_rideshare.json
bench-rideshare: build
	$(BUILD_DIR)/mast_bench --only rideshare --out $(BUILD_DIR)/bench_rideshare.json

# 21 free bodies under J3 for 6000 s against scipy's DOP853 (rtol 1e-13) on the same states
# (issue 16): CPU times, their ratio, the largest position difference; build/bench_free_bodies.json
bench-free-bodies: build
	/usr/bin/python3 bench/free_bodies_scipy.py --mast $(BUILD_DIR)/mast --out $(BUILD_DIR)/bench_free_bodies.json

# the same without the baseline and with shorter campaigns (~1 min); writes build/bench_quick.json
bench-quick: build
	$(BUILD_DIR)/mast_bench --quick --out $(BUILD_DIR)/bench_quick.json

# the build directories only: out/ holds the user's runs and campaigns (README)
clean:
	rm -rf $(BUILD_DIR) build-asan build-tsan build-fuzz
