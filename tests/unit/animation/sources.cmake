# Tests of renderer/animation.
