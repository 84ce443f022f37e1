# rtplan: `make demo` and `make test` install what is missing (Debian 12), build, run.
SHELL := /bin/bash
DEB_PACKAGES := cmake ninja-build g++ make libgtest-dev libgmock-dev libbenchmark-dev libyaml-cpp-dev \
                libcli11-dev nlohmann-json3-dev libboost-dev libpugixml-dev valgrind chromium \
                clang libclang-rt-14-dev \
                gcc-arm-none-eabi libstdc++-arm-none-eabi-picolibc picolibc-arm-none-eabi qemu-system-arm qemu-user \
                python3-pykwalify python3-ruamel.yaml python3-yaml python3-packaging \
                pybind11-dev python3-pybind11 python3-dev python3-numpy python3-pytest python3-matplotlib \
                python3-venv python3-setuptools python3-shapely python3-distributed \
                device-tree-compiler python3-pyelftools libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib \
                cyclonedds-dev cyclonedds-tools libfastrtps-dev fastddsgen pkg-config dpkg-dev sumo
SUDO := $(shell [ "$$(id -u)" = 0 ] || echo sudo)
JOBS ?= $(shell nproc)

.PHONY: all deps build package demo sim-check sim-check-sumo sim-check-highway sim-check-egos test test-long test-release test-sanitize test-memcheck test-python-install fuzz fuzz-build embedded zephyr bench bench-instructions bench-wcet bench-dds-flood clean
# Seconds each fuzzer runs: short in `make test`, long in `make fuzz`.
FUZZ_SECONDS ?= 20
FUZZ_TARGETS := commonroad config planner dds sim
# Warnings in the project's own code are errors in every build made here (WERROR=OFF to
# only see them); the packages keep the CMake default (warn only).
WERROR ?= ON

all: build

deps:
	@missing=$$(for p in $(DEB_PACKAGES); do \
	    dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q "install ok installed" || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  echo "Installing missing Debian packages: $$missing"; \
	  $(SUDO) apt-get update -qq && DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq --no-install-recommends $$missing; \
	fi

build: deps
	cmake --preset release -DRTPLAN_WERROR=$(WERROR)
	cmake --build --preset release -j $(JOBS)

# Debian packages for distribution: the default build's baseline x86-64 code with the AVX2
# kernels chosen at run time (a package runs on any x86-64), no tests; the .deb files land
# in build-package/.
package: deps
	cmake --preset release -B build-package -DRTPLAN_X86_64_V3=DISPATCH -DRTPLAN_BUILD_TESTS=OFF
	cmake --build build-package -j $(JOBS)
	cd build-package && cpack -G DEB

demo: build
	./build/bin/rtplan plan --out out/plan
	./build/bin/rtplan sim --out out/sim scenarios/ZAM_Tjunction-1_42_T-1.xml

# The closed loop over a whole scenario set (SET: a folder of ../shared, or all three with
# SET=all; scenarios-pool is unpacked into build/scenarios-pool first), judged by the
# independent checker (goal, collision, road, motion; then the traffic rules, reported); the
# last lines of each are the solved / planning-problem counts.
SET ?= all
SIM_SETS = $(if $(filter all,$(SET)),scenarios scenarios-large scenarios-pool,$(SET))
POOL_DIR := build/scenarios-pool
sim-check: build
	@for s in $(SIM_SETS); do \
	  echo "== $$s"; mkdir -p out/check; \
	  src=../shared/$$s; \
	  if [ $$s = scenarios-pool ]; then \
	    if [ ! -f $(POOL_DIR)/.unpacked ]; then \
	      mkdir -p $(POOL_DIR) && tar -xJf ../shared/scenarios-pool/scenarios-pool.tar.xz -C $(POOL_DIR) && touch $(POOL_DIR)/.unpacked; \
	    fi; src=$(POOL_DIR); \
	  fi; \
	  ./build/bin/rtplan sim --jobs $(JOBS) --out out/check/$$s $$src/*.xml > out/check/$$s.log 2>&1 || true; \
	  tail -1 out/check/$$s.log; \
	  /usr/bin/python3 ../shared/checker/score_sim.py --jobs $(JOBS) out/check/$$s $$src/*.xml | tail -2; \
	  /usr/bin/python3 ../shared/checker/rules.py --jobs $(JOBS) out/check/$$s $$src/*.xml | tail -1; \
	  if [ $$s = scenarios-pool ]; then /usr/bin/python3 tests/sim/pool_halves.py out/check/$$s; fi; \
	done

# The same sets and the four interactive scenarios among SUMO's traffic (rtplan sim
# --traffic sumo: the files converted, the recorded vehicles driven by SUMO), each run
# judged by the checker against its driven.xml (tests/sumo/judge_driven.py) and the rules.
SUMO_SETS = $(if $(filter all,$(SET)),scenarios-interactive scenarios scenarios-large scenarios-pool,$(SET))
sim-check-sumo: build
	@for s in $(SUMO_SETS); do \
	  echo "== $$s among SUMO's traffic"; mkdir -p out/check-sumo; \
	  src=../shared/$$s; files="$$src/*.xml"; \
	  if [ $$s = scenarios-interactive ]; then files="$$src/*/"; fi; \
	  if [ $$s = scenarios-pool ]; then \
	    if [ ! -f $(POOL_DIR)/.unpacked ]; then \
	      mkdir -p $(POOL_DIR) && tar -xJf ../shared/scenarios-pool/scenarios-pool.tar.xz -C $(POOL_DIR) && touch $(POOL_DIR)/.unpacked; \
	    fi; files="$(POOL_DIR)/*.xml"; \
	  fi; \
	  ./build/bin/rtplan sim --traffic sumo --jobs $(JOBS) --out out/check-sumo/$$s $$files > out/check-sumo/$$s.log 2>&1 || true; \
	  tail -1 out/check-sumo/$$s.log; \
	  /usr/bin/python3 tests/sumo/judge_driven.py --jobs $(JOBS) ../shared/checker out/check-sumo/$$s | tail -2; \
	done

# Highway recordings as CommonRoad's highD files are, none of which the sets have
# (tests/sim/synthetic_highway.py: simulated traffic at highD's 0.04 s step, one recorded
# car replaced by the ego as commonroad-dataset-converter replaces it; free-flowing and
# dense traffic), judged by the checker.
sim-check-highway: build
	@for t in free dense; do \
	  echo "== synthetic highway, $$t traffic"; d=out/check-highway/$$t; rm -rf $$d; mkdir -p $$d; \
	  /usr/bin/python3 tests/sim/synthetic_highway.py --files 60 --seed $$([ $$t = free ] && echo 1 || echo 2) --traffic $$t $$d/files; \
	  ./build/bin/rtplan sim --no-plots --jobs $(JOBS) --out $$d/runs $$d/files/*.xml > $$d/sim.log 2>&1 || true; \
	  tail -1 $$d/sim.log; \
	  /usr/bin/python3 ../shared/checker/score_sim.py --jobs $(JOBS) $$d/runs $$d/files/*.xml | tail -2; \
	done

# The recorded cars of the three sets as egos (tests/sim/ego_from_recording.py: up to 4
# per file, each problem made as the dataset converter makes one), judged by the checker.
sim-check-egos: build
	@if [ ! -f $(POOL_DIR)/.unpacked ]; then \
	  mkdir -p $(POOL_DIR) && tar -xJf ../shared/scenarios-pool/scenarios-pool.tar.xz -C $(POOL_DIR) && touch $(POOL_DIR)/.unpacked; \
	fi
	@d=out/check-egos; rm -rf $$d; mkdir -p $$d; \
	/usr/bin/python3 tests/sim/ego_from_recording.py --per-file 4 --min-seconds 3 $$d/files \
	  ../shared/scenarios/*.xml ../shared/scenarios-large/*.xml $(POOL_DIR)/*.xml 2>/dev/null; \
	./build/bin/rtplan sim --no-plots --jobs $(JOBS) --out $$d/runs $$d/files/*.xml > $$d/sim.log 2>&1 || true; \
	tail -1 $$d/sim.log; \
	/usr/bin/python3 ../shared/checker/score_sim.py --jobs $(JOBS) $$d/runs $$d/files/*.xml | tail -2

# Every test: the release suite, the same under ASan + UBSan, the core's unit tests under
# valgrind memcheck, and each fuzzer for FUZZ_SECONDS.
test: test-release test-sanitize test-memcheck embedded test-python-install
	ZEPHYR_OPTIONAL=1 $(MAKE) --no-print-directory zephyr
	$(MAKE) --no-print-directory fuzz FUZZ_SECONDS=20

# The long runs, outside `make test` (which stays within 25 minutes on a 2-core machine): the
# three scenario sets in closed loop judged by the checkers (sim-check), the same among SUMO's
# traffic (sim-check-sumo), highway recordings as highD's and the recorded cars as egos
# (sim-check-highway, sim-check-egos), then each fuzzer for LONG_FUZZ_SECONDS.
LONG_FUZZ_SECONDS ?= 600
test-long: sim-check sim-check-sumo sim-check-highway sim-check-egos
	$(MAKE) --no-print-directory fuzz FUZZ_SECONDS=$(LONG_FUZZ_SECONDS)

test-release: build
	ctest --preset release -j $(JOBS)

# The suite under clang's AddressSanitizer + UndefinedBehaviorSanitizer, in the same build
# as the fuzzers (preset fuzz: one sanitizer build, not two; the gcc preset asan does the
# same with gcc). Not here: the allocation test (its counting malloc would replace ASan's),
# the browser test (it only drives Chromium) and the Python module (an ASan module cannot
# load into an uninstrumented interpreter); all three run in the release suite.
test-sanitize: deps
	cmake --preset fuzz -DRTPLAN_WERROR=$(WERROR)
	cmake --build --preset fuzz -j $(JOBS)
	ctest --test-dir build-fuzz -j $(JOBS) --output-on-failure -E 'alloc\.|browser\.'

# The README's install path: pip into a virtual environment that sees Debian's packages,
# then the Python tests against the installed module.
test-python-install: build
	rm -rf build/venv
	/usr/bin/python3 -m venv --system-site-packages build/venv
	build/venv/bin/pip install --no-build-isolation --no-deps --quiet .
	cd build && RTPLAN_CLI=$(CURDIR)/build/bin/rtplan MPLBACKEND=Agg venv/bin/python -m pytest -q -p no:cacheprovider ../python/tests

test-memcheck: build
	valgrind --quiet --error-exitcode=1 --leak-check=full --errors-for-leak-kinds=definite \
	  ./build/bin/rtplan_unit_test --gtest_brief=1
	valgrind --quiet --error-exitcode=1 --leak-check=full --errors-for-leak-kinds=definite \
	  ./build/bin/rtplan_property_test --count 200 --seed 1

# The core on Arm Cortex-R52 and Cortex-R5F (bare metal, picolibc): image checks (no heap,
# no exceptions, no soft-float doubles; sizes, stack frames), then the scene runner in QEMU,
# compared bit for bit with the host build; prints instruction counts per plan.
embedded: build
	cmake --preset arm-r52 -DRTPLAN_WERROR=$(WERROR)
	cmake --build --preset arm-r52 -j $(JOBS)
	cmake --preset arm-r5f -DRTPLAN_WERROR=$(WERROR)
	cmake --build --preset arm-r5f -j $(JOBS)
	bash embedded/check_image.sh build-arm-r52/bin/rtplan_embedded.elf build-arm-r52
	bash embedded/check_image.sh build-arm-r5f/bin/rtplan_embedded.elf build-arm-r5f
	bash embedded/run_qemu.sh r52 build-arm-r52/bin/rtplan_embedded.elf build/bin/rtplan_embedded_host out/embedded
	bash embedded/run_qemu.sh r5f build-arm-r5f/bin/rtplan_embedded.elf build/bin/rtplan_embedded_host out/embedded
	bash embedded/check_constructed.sh out/embedded/target_r52.txt build-arm-r52/bin/rtplan_replay.elf build/bin/rtplan_replay_host out/embedded
	bash tests/packaging/arm_consumer_test.sh $(CURDIR)/build-arm-r52 $(CURDIR)/build/bin/example_01_plan_one_cycle $(CURDIR) $(CURDIR)/build/arm-consumer

# The Zephyr sample built with Zephyr's own build system for qemu_cortex_r5 (built, checked)
# and mps2_an521 (built, checked, run in QEMU and compared with the host build bit for bit).
# The Zephyr tree: ZEPHYR_WORKSPACE or ZEPHYR_TARBALL, else ../shared/zephyr (see the script).
zephyr: build
	bash tests/zephyr/build_and_run.sh build-zephyr build/bin/rtplan_embedded_host out/zephyr

fuzz-build: deps
	cmake --preset fuzz -DRTPLAN_WERROR=$(WERROR)
	cmake --build --preset fuzz -j $(JOBS) $(addprefix --target rtplan_fuzz_,$(FUZZ_TARGETS))

# libFuzzer on each target for FUZZ_SECONDS (make fuzz FUZZ_SECONDS=3600 for a long run).
# New inputs go to build-fuzz/corpus/<target>, crashes to build-fuzz/crashes/; a crash
# fails the run: keep its input in tests/fuzz/regressions/<target>/ with the fix.
fuzz: fuzz-build
	@set -e; for t in $(FUZZ_TARGETS); do \
	  mkdir -p build-fuzz/corpus/$$t build-fuzz/crashes; \
	  seeds="tests/fuzz/corpus/$$t"; \
	  if [ $$t = commonroad ] || [ $$t = sim ]; then seeds="$$seeds scenarios"; [ -d ../shared/scenarios ] && seeds="$$seeds ../shared/scenarios"; fi; \
	  echo "== fuzz $$t for $(FUZZ_SECONDS) s"; \
	  ./build-fuzz/bin/rtplan_fuzz_$$t -max_total_time=$(FUZZ_SECONDS) -print_final_stats=1 -timeout=10 \
	    -artifact_prefix=build-fuzz/crashes/$$t- build-fuzz/corpus/$$t $$seeds 2>build-fuzz/fuzz_$$t.log \
	    || { tail -40 build-fuzz/fuzz_$$t.log; exit 1; }; \
	  grep -E 'stat::number_of_executed_units|stat::average_exec_per_sec|stat::new_units_added' build-fuzz/fuzz_$$t.log; \
	done

bench: build
	./build/bin/rtplan bench --json out/bench/bench.json

# Executed instructions per trajectory (callgrind; stable on a shared machine).
# Executed instructions per trajectory for each case of issue 20's table, with its target.
bench-instructions: build
	bash bench/instruction_table.sh

# The worst cycle, measured (docs/wcet.md): every cycle of every run of WCET_SETS recorded
# (rtplan sim --record-every-cycle), replayed on the Cortex-R52 in QEMU (instructions) and on
# the host, compared bit for bit; the distribution, the ten worst cycles and the plot in
# out/wcet/ (report.md, wcet.png). About 10 minutes on 2 cores for the three sets.
WCET_SETS ?= scenarios scenarios-large scenarios-pool
bench-wcet: build
	cmake --preset arm-r52 -DRTPLAN_WERROR=$(WERROR)
	cmake --build --preset arm-r52 -j $(JOBS) --target rtplan_replay.elf
	bash bench/wcet.sh out/wcet $(JOBS) $(POOL_DIR) $(WCET_SETS)

# The DDS node's (FLOOD_PROCESS=supervisor: the supervisor's) memory under a flood of
# FLOOD_RATE states a second for FLOOD_SECONDS; FLOOD_KIND=objects with as many obstacle
# lists, FLOOD_KIND=mixed valid and malformed inputs and 200-point primaries: RSS at 5 s and
# every 30 s, then start, end, min and max.
FLOOD_SECONDS ?= 600
FLOOD_RATE ?= 6000
FLOOD_KIND ?=
FLOOD_PROCESS ?= node
bench-dds-flood: build
	bash tests/dds/flood_rss.sh build/bin/rtplan build/bin/rtplan_dds_probe $(FLOOD_SECONDS) $(FLOOD_RATE) out/dds_flood_$(FLOOD_PROCESS) "$(FLOOD_KIND)" $(FLOOD_PROCESS)

clean:
	rm -rf build build-debug build-asan build-fuzz build-arm-r52 build-arm-r5f build-zephyr out
