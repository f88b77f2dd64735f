# bench/: benchmarks (figures printed, never asserted in tests).
