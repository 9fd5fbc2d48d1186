# Tests of renderer/farm (target_sources(unit_tests PRIVATE ...)).
