# Tests of renderer/turntable (target_sources(unit_tests PRIVATE ...)).
