# rtplan: `make demo` and `make test` install what is missing (Debian 12), build, run.
SHELL := /bin/bash
DEB_PACKAGES := cmake ninja-build g++ make libgtest-dev libgmock-dev libbenchmark-dev libyaml-cpp-dev \
                libcli11-dev nlohmann-json3-dev libboost-dev libpugixml-dev valgrind chromium
SUDO := $(shell [ "$$(id -u)" = 0 ] || echo sudo)
JOBS ?= $(shell nproc)

.PHONY: all deps build demo test bench bench-instructions clean

all: build

deps:
	@missing=$$(for p in $(DEB_PACKAGES); do \
	    dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q "install ok installed" || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  echo "Installing missing Debian packages: $$missing"; \
	  $(SUDO) apt-get update -qq && DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq --no-install-recommends $$missing; \
	fi

build: deps
	cmake --preset release
	cmake --build --preset release -j $(JOBS)

demo: build
	./build/bin/rtplan plan --out out/plan
	./build/bin/rtplan sim --out out/sim scenarios/ZAM_Tjunction-1_42_T-1.xml

test: build
	ctest --preset release -j $(JOBS)

bench: build
	./build/bin/rtplan bench --json out/bench/bench.json

# Executed instructions per trajectory (callgrind; stable on a shared machine).
bench-instructions: build
	bash bench/instructions.sh

clean:
	rm -rf build build-debug build-asan out
