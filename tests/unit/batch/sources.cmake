# Tests of renderer/batch (target_sources(unit_tests PRIVATE ...)).
