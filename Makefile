# ropewrap — top-level entry points. Every target installs missing Debian packages first
# (scripts/install-deps.sh is idempotent and quick when nothing is missing), configures the
# CMake build in build/ and builds with ccache; binaries land in build/bin/.
#
#   make demo    one autonomous simulated wrapping session of Rod1 x Rope1 and its report (out/demo/report.html)
#   make test    build and run every test (CTest)
#   make bench   build and run the Google Benchmark binary (JSON in out/bench/)
#   make sweep   the physics acceptance sweep; rewrites its table in docs/simulation.md
#   make fuzz    the frame loader + perception libFuzzer target for FUZZ_SECONDS (clang, build-fuzz/)

BUILD ?= build
JOBS ?= 2
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release
FUZZ_SECONDS ?= 180

.PHONY: all deps configure build test demo bench sweep fuzz clean

all: build

deps:
	@bash scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD) $(CMAKE_FLAGS) > /dev/null

build: configure
	@cmake --build $(BUILD) -j$(JOBS)

test: build
	cd $(BUILD) && ctest --output-on-failure -j$(JOBS)

demo: build
	@rm -rf out/demo
	@$(BUILD)/bin/ropewrap sim --scenario scenarios/paper/rod1_rope1.yaml --out out/demo; \
	  status=$$?; \
	  if [ $$status -gt 1 ]; then exit $$status; fi; \
	  if [ $$status -eq 1 ]; then echo "demo: the session stopped without converging (see its stop_reason)"; fi; \
	  echo "demo: open out/demo/report.html (result.json, session.log and every wrap's frames in out/demo/)"

bench: build
	@mkdir -p out/bench
	$(BUILD)/bin/ropewrap-bench --benchmark_format=console \
	  --benchmark_out=out/bench/$$(hostname).json --benchmark_out_format=json

sweep: build
	$(BUILD)/bin/ropewrap sim-sweep --out out/sweep --doc docs/simulation.md

fuzz:
	@bash scripts/install-deps.sh --fuzz
	@CC=clang CXX=clang++ cmake -S . -B build-fuzz -DROPEWRAP_BUILD_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo > /dev/null
	@cmake --build build-fuzz -j$(JOBS) --target frame_fuzzer
	@mkdir -p out/fuzz/corpus
	build-fuzz/bin/frame_fuzzer --make-seed out/fuzz/corpus
	build-fuzz/bin/frame_fuzzer out/fuzz/corpus -max_total_time=$(FUZZ_SECONDS) -rss_limit_mb=4096 \
	  -artifact_prefix=out/fuzz/

clean:
	rm -rf $(BUILD) build-fuzz out
