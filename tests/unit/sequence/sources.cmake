# Tests of renderer/sequence.
