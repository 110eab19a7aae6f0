# Google Benchmark programs; scripts/bench.sh runs them and writes bench/RESULTS.md.
