# The whole set-up on a fresh Debian 12 machine: `make report` and `make test`.
# Every target installs what is missing first (make deps).

BUILD   ?= build
JOBS    ?= $(shell nproc 2>/dev/null || echo 2)
CMAKE_FLAGS ?=

# Debian 12 packages the project needs: compiler and build tools, libraries, gnuplot,
# jq and xmllint (libxml2-utils; the CLI tests read JSON and JUnit XML with them),
# chromium (the report page test renders index.html).
PACKAGES := g++ make cmake pkg-config \
            libeigen3-dev libsundials-dev libgsl-dev libgtest-dev \
            libtomlplusplus-dev libcli11-dev nlohmann-json3-dev libfmt-dev \
            libbenchmark-dev gnuplot-nox jq libxml2-utils chromium

.PHONY: deps configure build test report quick-report sanitize fuzz clean

deps:
	@missing=""; \
	for p in $(PACKAGES); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" || missing="$$missing $$p"; \
	done; \
	if [ -z "$$missing" ]; then echo "deps: all $(words $(PACKAGES)) packages present"; exit 0; fi; \
	echo "deps: missing:$$missing"; \
	if [ "$$(id -u)" != 0 ]; then \
	  echo "deps: not root; run:"; \
	  echo "  sudo apt-get update && sudo apt-get install -y --no-install-recommends$$missing"; \
	  exit 1; \
	fi; \
	export DEBIAN_FRONTEND=noninteractive; \
	apt-get update && apt-get install -y --no-install-recommends $$missing

configure: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

build: configure
	cmake --build $(BUILD) -j $(JOBS)

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

report: build
	$(BUILD)/cli/eulerlab report --out reports

quick-report: build
	$(BUILD)/cli/eulerlab report --quick --out $(BUILD)/quick-report

# The whole ctest suite built with ASan and UBSan (CMake option EULERLAB_SANITIZE) in its
# own folder. Every report is also logged under sanitizer-logs/, and any log fails the
# target, so a report inside a test that ignores its command's exit status still counts;
# the exit code 99 makes a sanitized process distinguishable from the CLI's own 1, 2, 3.
SANITIZE_BUILD ?= build-sanitize
SANITIZE_LOGS = $(abspath $(SANITIZE_BUILD))/sanitizer-logs
sanitize: deps
	cmake -S . -B $(SANITIZE_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DEULERLAB_SANITIZE=ON $(CMAKE_FLAGS)
	cmake --build $(SANITIZE_BUILD) -j $(JOBS)
	rm -rf $(SANITIZE_LOGS) && mkdir -p $(SANITIZE_LOGS)
	cd $(SANITIZE_BUILD) && \
	  ASAN_OPTIONS=exitcode=99:detect_leaks=1:log_path=$(SANITIZE_LOGS)/asan \
	  UBSAN_OPTIONS=exitcode=99:print_stacktrace=1:log_path=$(SANITIZE_LOGS)/ubsan \
	  ctest --output-on-failure -j $(JOBS)
	@if [ -n "$$(ls -A $(SANITIZE_LOGS))" ]; then \
	  echo "sanitize: reports in $(SANITIZE_LOGS):"; cat $(SANITIZE_LOGS)/*; exit 1; fi
	@echo "sanitize: the whole suite ran clean under ASan and UBSan"

# libFuzzer (clang) on the scene loader, the CLI options and the readers of check, under ASan and UBSan, in its
# own folder; it installs clang's packages, which nothing else needs. FUZZ_RUNS
# executions per target (the documented long run is 10^6); inputs that grow coverage are
# kept in FUZZ_BUILD/corpus/, a finding is written as crash-*, timeout-* or oom-* there
# and fails the target.
FUZZ_BUILD ?= build-fuzz
FUZZ_PACKAGES := clang libclang-rt-14-dev
FUZZ_RUNS ?= 1000000
FUZZ_FLAGS = -runs=$(FUZZ_RUNS) -timeout=10 -rss_limit_mb=2048 -max_len=8192 -print_final_stats=1
fuzz:
	$(MAKE) deps PACKAGES="$(PACKAGES) $(FUZZ_PACKAGES)"
	CC=clang CXX=clang++ cmake -S . -B $(FUZZ_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DEULERLAB_SANITIZE=ON -DEULERLAB_FUZZ=ON $(CMAKE_FLAGS)
	cmake --build $(FUZZ_BUILD) -j $(JOBS) --target fuzz_scene fuzz_cli_options fuzz_check
	mkdir -p $(FUZZ_BUILD)/corpus/scene $(FUZZ_BUILD)/corpus/cli $(FUZZ_BUILD)/corpus/check
	cd $(FUZZ_BUILD) && UBSAN_OPTIONS=print_stacktrace=1 ./tests/fuzz/fuzz_scene $(FUZZ_FLAGS) \
	  -dict=$(CURDIR)/tests/fuzz/scene.dict corpus/scene $(CURDIR)/scenes $(CURDIR)/tests/fuzz/scene_seeds
	cd $(FUZZ_BUILD) && UBSAN_OPTIONS=print_stacktrace=1 ./tests/fuzz/fuzz_cli_options $(FUZZ_FLAGS) \
	  -dict=$(CURDIR)/tests/fuzz/cli.dict corpus/cli $(CURDIR)/tests/fuzz/cli_seeds
	cd $(FUZZ_BUILD) && UBSAN_OPTIONS=print_stacktrace=1 ./tests/fuzz/fuzz_check $(FUZZ_FLAGS) \
	  -dict=$(CURDIR)/tests/fuzz/check.dict corpus/check $(CURDIR)/tests/fuzz/check_seeds

clean:
	rm -rf $(BUILD) $(SANITIZE_BUILD) $(FUZZ_BUILD)
