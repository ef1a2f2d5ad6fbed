// ropewrap-bench: every benchmark of the project in one Google Benchmark binary (DESIGN §3.4).
// Read its figures from `--benchmark_format=json`; `make bench` stores them under out/bench/.

#include <benchmark/benchmark.h>

BENCHMARK_MAIN();
