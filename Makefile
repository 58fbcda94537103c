# The whole set-up on a fresh Debian 12 machine: `make report` and `make test`.
# Every target installs what is missing first (make deps).

BUILD   ?= build
JOBS    ?= $(shell nproc 2>/dev/null || echo 2)
CMAKE_FLAGS ?=

# Debian 12 packages the project needs: compiler and build tools, libraries, gnuplot,
# jq and xmllint (libxml2-utils; the CLI tests read JSON and JUnit XML with them).
PACKAGES := g++ make cmake pkg-config \
            libeigen3-dev libsundials-dev libgsl-dev libgtest-dev \
            libtomlplusplus-dev libcli11-dev nlohmann-json3-dev libfmt-dev \
            libbenchmark-dev gnuplot-nox jq libxml2-utils

.PHONY: deps configure build test report quick-report clean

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

clean:
	rm -rf $(BUILD)
