# Google Benchmark binaries.
