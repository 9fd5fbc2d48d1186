# Google Benchmark programs (not tests): run them by hand, they print ratios.
