# The frame-sequence helpers: frame lists, output path patterns, resume checks.
